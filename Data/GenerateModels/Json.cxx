#include "Json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace afm::data
{
JsonValue JsonValue::Boolean(bool value)
{
  JsonValue v;
  v.kind_ = Kind::Boolean;
  v.boolean_ = value;
  return v;
}

JsonValue JsonValue::Number(double value)
{
  JsonValue v;
  v.kind_ = Kind::Number;
  v.number_ = value;
  return v;
}

JsonValue JsonValue::String(std::string value)
{
  JsonValue v;
  v.kind_ = Kind::String;
  v.string_ = std::move(value);
  return v;
}

JsonValue JsonValue::Array()
{
  JsonValue v;
  v.kind_ = Kind::Array;
  return v;
}

JsonValue JsonValue::Object()
{
  JsonValue v;
  v.kind_ = Kind::Object;
  return v;
}

void JsonValue::Require(Kind kind, const char* what) const
{
  if (kind_ != kind)
  {
    throw std::runtime_error(std::string("JSON value is not ") + what);
  }
}

bool JsonValue::AsBoolean() const
{
  Require(Kind::Boolean, "a boolean");
  return boolean_;
}

double JsonValue::AsNumber() const
{
  Require(Kind::Number, "a number");
  return number_;
}

int JsonValue::AsInt() const
{
  Require(Kind::Number, "a number");
  if (number_ != std::floor(number_))
  {
    throw std::runtime_error("JSON number is not an integer");
  }
  return static_cast<int>(number_);
}

const std::string& JsonValue::AsString() const
{
  Require(Kind::String, "a string");
  return string_;
}

const std::vector<JsonValue>& JsonValue::Items() const
{
  Require(Kind::Array, "an array");
  return items_;
}

const std::vector<std::pair<std::string, JsonValue>>& JsonValue::Members() const
{
  Require(Kind::Object, "an object");
  return members_;
}

bool JsonValue::Has(const std::string& key) const
{
  Require(Kind::Object, "an object");
  for (const auto& member : members_)
  {
    if (member.first == key)
    {
      return true;
    }
  }
  return false;
}

const JsonValue& JsonValue::operator[](const std::string& key) const
{
  Require(Kind::Object, "an object");
  for (const auto& member : members_)
  {
    if (member.first == key)
    {
      return member.second;
    }
  }
  throw std::runtime_error("JSON object has no member \"" + key + "\"");
}

void JsonValue::Append(JsonValue item)
{
  Require(Kind::Array, "an array");
  items_.push_back(std::move(item));
}

void JsonValue::Set(const std::string& key, JsonValue value)
{
  Require(Kind::Object, "an object");
  for (auto& member : members_)
  {
    if (member.first == key)
    {
      member.second = std::move(value);
      return;
    }
  }
  members_.emplace_back(key, std::move(value));
}

namespace
{
void DumpString(std::string& out, const std::string& text)
{
  out += '"';
  for (const char c : text)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
          out += escaped;
        }
        else
        {
          out += c;
        }
    }
  }
  out += '"';
}

void DumpNumber(std::string& out, double value)
{
  if (!std::isfinite(value))
  {
    throw std::runtime_error("JSON cannot hold a non-finite number");
  }
  char text[32];
  // 12 significant digits: exact for the counts, and far finer than the 1e-6 comparisons.
  std::snprintf(text, sizeof text, "%.12g", value);
  out += text;
}
} // namespace

void JsonValue::DumpTo(std::string& out, int indent) const
{
  const std::string pad(static_cast<size_t>(indent) + 2, ' ');
  switch (kind_)
  {
    case Kind::Null:
      out += "null";
      break;
    case Kind::Boolean:
      out += boolean_ ? "true" : "false";
      break;
    case Kind::Number:
      DumpNumber(out, number_);
      break;
    case Kind::String:
      DumpString(out, string_);
      break;
    case Kind::Array:
    {
      bool flat = true;
      for (const JsonValue& item : items_)
      {
        flat = flat && item.kind_ == Kind::Number;
      }
      out += '[';
      for (size_t i = 0; i < items_.size(); ++i)
      {
        out += i == 0 ? "" : ",";
        out += flat ? (i == 0 ? "" : " ") : "\n" + pad;
        items_[i].DumpTo(out, indent + 2);
      }
      if (!flat && !items_.empty())
      {
        out += "\n" + std::string(static_cast<size_t>(indent), ' ');
      }
      out += ']';
      break;
    }
    case Kind::Object:
      out += '{';
      for (size_t i = 0; i < members_.size(); ++i)
      {
        out += i == 0 ? "\n" : ",\n";
        out += pad;
        DumpString(out, members_[i].first);
        out += ": ";
        members_[i].second.DumpTo(out, indent + 2);
      }
      if (!members_.empty())
      {
        out += "\n" + std::string(static_cast<size_t>(indent), ' ');
      }
      out += '}';
      break;
  }
}

std::string JsonValue::Dump() const
{
  std::string out;
  DumpTo(out, 0);
  out += '\n';
  return out;
}

namespace
{
class Parser
{
public:
  explicit Parser(const std::string& text)
    : text_(text)
  {
  }

  JsonValue ParseDocument()
  {
    JsonValue value = ParseValue();
    SkipSpace();
    if (position_ != text_.size())
    {
      Fail("trailing characters");
    }
    return value;
  }

private:
  [[noreturn]] void Fail(const std::string& what) const
  {
    throw std::runtime_error("JSON syntax error at offset " + std::to_string(position_) + ": " +
                             what);
  }

  void SkipSpace()
  {
    while (position_ < text_.size() && (text_[position_] == ' ' || text_[position_] == '\n' ||
                                        text_[position_] == '\r' || text_[position_] == '\t'))
    {
      ++position_;
    }
  }

  bool Consume(char expected)
  {
    SkipSpace();
    if (position_ < text_.size() && text_[position_] == expected)
    {
      ++position_;
      return true;
    }
    return false;
  }

  void Expect(char expected)
  {
    if (!Consume(expected))
    {
      Fail(std::string("expected '") + expected + "'");
    }
  }

  bool ConsumeWord(const char* word)
  {
    const std::string w(word);
    if (text_.compare(position_, w.size(), w) == 0)
    {
      position_ += w.size();
      return true;
    }
    return false;
  }

  JsonValue ParseValue()
  {
    SkipSpace();
    if (position_ >= text_.size())
    {
      Fail("unexpected end");
    }
    const char c = text_[position_];
    if (c == '{')
    {
      return ParseObject();
    }
    if (c == '[')
    {
      return ParseArray();
    }
    if (c == '"')
    {
      return JsonValue::String(ParseString());
    }
    if (ConsumeWord("true"))
    {
      return JsonValue::Boolean(true);
    }
    if (ConsumeWord("false"))
    {
      return JsonValue::Boolean(false);
    }
    if (ConsumeWord("null"))
    {
      return JsonValue();
    }
    return ParseNumber();
  }

  JsonValue ParseObject()
  {
    Expect('{');
    JsonValue object = JsonValue::Object();
    if (Consume('}'))
    {
      return object;
    }
    do
    {
      SkipSpace();
      const std::string key = ParseString();
      Expect(':');
      object.Set(key, ParseValue());
    } while (Consume(','));
    Expect('}');
    return object;
  }

  JsonValue ParseArray()
  {
    Expect('[');
    JsonValue array = JsonValue::Array();
    if (Consume(']'))
    {
      return array;
    }
    do
    {
      array.Append(ParseValue());
    } while (Consume(','));
    Expect(']');
    return array;
  }

  std::string ParseString()
  {
    if (position_ >= text_.size() || text_[position_] != '"')
    {
      Fail("expected a string");
    }
    ++position_;
    std::string result;
    while (position_ < text_.size() && text_[position_] != '"')
    {
      char c = text_[position_++];
      if (c == '\\')
      {
        if (position_ >= text_.size())
        {
          Fail("unterminated escape");
        }
        const char e = text_[position_++];
        switch (e)
        {
          case 'n':
            c = '\n';
            break;
          case 't':
            c = '\t';
            break;
          case 'r':
            c = '\r';
            break;
          case 'b':
            c = '\b';
            break;
          case 'f':
            c = '\f';
            break;
          case 'u':
          {
            if (position_ + 4 > text_.size())
            {
              Fail("short \\u escape");
            }
            const long code = std::strtol(text_.substr(position_, 4).c_str(), nullptr, 16);
            position_ += 4;
            if (code > 0x7f)
            {
              Fail("non-ASCII \\u escape is not supported");
            }
            c = static_cast<char>(code);
            break;
          }
          default:
            c = e; // \" \\ \/
        }
      }
      result += c;
    }
    if (position_ >= text_.size())
    {
      Fail("unterminated string");
    }
    ++position_;
    return result;
  }

  JsonValue ParseNumber()
  {
    const char* begin = text_.c_str() + position_;
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    if (end == begin)
    {
      Fail("expected a value");
    }
    position_ += static_cast<size_t>(end - begin);
    return JsonValue::Number(value);
  }

  const std::string& text_;
  size_t position_ = 0;
};
} // namespace

JsonValue ParseJson(const std::string& text)
{
  return Parser(text).ParseDocument();
}
} // namespace afm::data
