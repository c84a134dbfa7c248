#include "OCCTMessages.h"

#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <Message_PrinterOStream.hxx>
#include <Standard_Mutex.hxx>

#include <mutex>

namespace afm
{
namespace
{
std::mutex CaptureMutex;
std::vector<std::string>* ActiveSink = nullptr;

// Keeps warnings and failures for the caller; never writes to the console.
class CollectingPrinter : public Message_Printer
{
public:
  CollectingPrinter() { myTraceLevel = Message_Warning; }

protected:
  void send(const TCollection_AsciiString& text, const Message_Gravity gravity) const override
  {
    if (gravity < myTraceLevel || ActiveSink == nullptr)
    {
      return;
    }
    ActiveSink->emplace_back(text.ToCString());
  }
};

// Replaces OCCT's console printers once per process by the collecting printer.
void installCollectingPrinter()
{
  static std::once_flag once;
  std::call_once(once,
                 []
                 {
                   const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
                   messenger->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
                   messenger->AddPrinter(new CollectingPrinter());
                 });
}
}

ScopedOCCTMessageCapture::ScopedOCCTMessageCapture(std::vector<std::string>& sink)
{
  installCollectingPrinter();
  CaptureMutex.lock();
  ActiveSink = &sink;
}

ScopedOCCTMessageCapture::~ScopedOCCTMessageCapture()
{
  ActiveSink = nullptr;
  CaptureMutex.unlock();
}
}
