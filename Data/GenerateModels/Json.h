// A minimal JSON value with a parser and a pretty printer: enough for models.json, whose format
// this program owns, without another dependency.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace afm::data
{
class JsonValue
{
public:
  enum class Kind
  {
    Null,
    Boolean,
    Number,
    String,
    Array,
    Object
  };

  JsonValue() = default;
  static JsonValue Boolean(bool value);
  static JsonValue Number(double value);
  static JsonValue String(std::string value);
  static JsonValue Array();
  static JsonValue Object();

  Kind GetKind() const { return kind_; }
  bool AsBoolean() const;
  double AsNumber() const;
  int AsInt() const;
  const std::string& AsString() const;
  const std::vector<JsonValue>& Items() const;
  const std::vector<std::pair<std::string, JsonValue>>& Members() const;

  // Object member lookup; throws naming the key when it is absent.
  const JsonValue& operator[](const std::string& key) const;
  bool Has(const std::string& key) const;

  void Append(JsonValue item);                       // arrays
  void Set(const std::string& key, JsonValue value); // objects, keeps insertion order

  // Two-space indented text; arrays of numbers stay on one line.
  std::string Dump() const;

private:
  void Require(Kind kind, const char* what) const;
  void DumpTo(std::string& out, int indent) const;

  Kind kind_ = Kind::Null;
  bool boolean_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

// Throws std::runtime_error with the offset of the first syntax error.
JsonValue ParseJson(const std::string& text);
} // namespace afm::data
