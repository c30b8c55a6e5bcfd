// Recursive-descent JSON reader (grammar of RFC 8259).
#include "seatfe/io/json_reader.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "seatfe/core/error.hpp"

namespace seatfe::io {

namespace {

class Parser {
 public:
  Parser(const std::string& t, const std::string& s) : text_(t), source_(s) {}

  JsonValue document() {
    JsonValue v = value(0);
    skip();
    if (pos_ < text_.size()) fail("unexpected text after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(here(), what); }

  std::string here() const {
    int line = 1, col = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    return source_ + ":" + std::to_string(line) + ":" + std::to_string(col);
  }

  void skip() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' ||
                                   text_[pos_] == '\r' || text_[pos_] == '\t'))
      ++pos_;
  }

  char peek() {
    skip();
    if (pos_ >= text_.size()) fail("unexpected end of the file, expected a JSON value");
    return text_[pos_];
  }

  void expect(const char* word) {
    for (const char* c = word; *c; ++c, ++pos_)
      if (pos_ >= text_.size() || text_[pos_] != *c) fail(std::string("expected '") + word + "'");
  }

  JsonValue value(int depth) {
    if (depth > 256) fail("nesting deeper than 256 levels");
    const char c = peek();
    const std::string at = here();
    JsonValue v;
    if (c == '{') {
      v = object(depth);
    } else if (c == '[') {
      v = array(depth);
    } else if (c == '"') {
      v = JsonValue(string());
    } else if (c == 't') {
      expect("true");
      v = JsonValue(true);
    } else if (c == 'f') {
      expect("false");
      v = JsonValue(false);
    } else if (c == 'n') {
      expect("null");
      v = JsonValue();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      v = JsonValue(number());
    } else {
      fail(std::string("unexpected character '") + c + "', expected a JSON value");
    }
    v.where = at;
    return v;
  }

  JsonValue object(int depth) {
    ++pos_;
    JsonValue::Object o;
    if (peek() == '}') {
      ++pos_;
      return JsonValue(std::move(o));
    }
    for (;;) {
      if (peek() != '"') fail("expected a member name in double quotes");
      std::string key = string();
      if (peek() != ':') fail("expected ':' after the member name \"" + key + "\"");
      ++pos_;
      o.emplace_back(std::move(key), value(depth + 1));
      const char c = peek();
      ++pos_;
      if (c == '}') break;
      if (c != ',') {
        --pos_;
        fail("expected ',' or '}' in an object");
      }
    }
    return JsonValue(std::move(o));
  }

  JsonValue array(int depth) {
    ++pos_;
    JsonValue::Array a;
    if (peek() == ']') {
      ++pos_;
      return JsonValue(std::move(a));
    }
    for (;;) {
      a.push_back(value(depth + 1));
      const char c = peek();
      ++pos_;
      if (c == ']') break;
      if (c != ',') {
        --pos_;
        fail("expected ',' or ']' in an array");
      }
    }
    return JsonValue(std::move(a));
  }

  std::string string() {
    ++pos_;  // opening quote
    std::string s;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (static_cast<unsigned char>(c) < 0x20) fail("control character inside a string");
      if (c != '\\') {
        s += c;
        continue;
      }
      if (pos_ >= text_.size()) break;
      c = text_[pos_++];
      switch (c) {
        case '"':
        case '\\':
        case '/':
          s += c;
          break;
        case 'b':
          s += '\b';
          break;
        case 'f':
          s += '\f';
          break;
        case 'n':
          s += '\n';
          break;
        case 'r':
          s += '\r';
          break;
        case 't':
          s += '\t';
          break;
        case 'u': {
          if (pos_ + 4 > text_.size()) fail("short \\u escape");
          const unsigned long cp = std::strtoul(text_.substr(pos_, 4).c_str(), nullptr, 16);
          pos_ += 4;
          // UTF-8 of a code point of the basic plane (surrogate pairs are kept as two)
          if (cp < 0x80) {
            s += char(cp);
          } else if (cp < 0x800) {
            s += char(0xC0 | (cp >> 6));
            s += char(0x80 | (cp & 0x3F));
          } else {
            s += char(0xE0 | (cp >> 12));
            s += char(0x80 | ((cp >> 6) & 0x3F));
            s += char(0x80 | (cp & 0x3F));
          }
          break;
        }
        default:
          fail(std::string("unknown escape '\\") + c + "'");
      }
    }
    if (pos_ >= text_.size()) fail("unterminated string");
    ++pos_;  // closing quote
    return s;
  }

  double number() {
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    const double d = std::strtod(begin, &end);
    if (end == begin) fail("malformed number");
    pos_ += static_cast<std::size_t>(end - begin);
    return d;
  }

  const std::string& text_;
  std::string source_;
  std::size_t pos_ = 0;
};

std::string kind(const JsonValue& v) {
  return v.is_null()     ? "null"
         : v.is_number() ? "a number"
         : v.is_string() ? "a string"
         : v.is_array()  ? "an array"
         : v.is_object() ? "an object"
                         : "a boolean";
}

}  // namespace

double JsonValue::number(const std::string& what) const {
  if (!is_number()) throw InputError(where, what + ": expected a number, found " + kind(*this));
  return std::get<double>(v_);
}
const std::string& JsonValue::string(const std::string& what) const {
  if (!is_string()) throw InputError(where, what + ": expected a string, found " + kind(*this));
  return std::get<std::string>(v_);
}
const JsonValue::Array& JsonValue::array(const std::string& what) const {
  if (!is_array()) throw InputError(where, what + ": expected an array, found " + kind(*this));
  return std::get<Array>(v_);
}
const JsonValue::Object& JsonValue::object(const std::string& what) const {
  if (!is_object()) throw InputError(where, what + ": expected an object, found " + kind(*this));
  return std::get<Object>(v_);
}
const JsonValue* JsonValue::find(const std::string& key) const {
  if (!is_object()) return nullptr;
  for (const auto& [k, v] : std::get<Object>(v_))
    if (k == key) return &v;
  return nullptr;
}

JsonValue parse_json(const std::string& text, const std::string& source) {
  return Parser(text, source).document();
}

JsonValue read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_json(ss.str(), path);
}

}  // namespace seatfe::io
