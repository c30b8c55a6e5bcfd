// JSON (RFC 8259) through nlohmann/json's SAX parser, built into JsonValue with the line and
// column where each value starts (docs/user-guide.md "Frames").
#include "seatfe/io/json_reader.hpp"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "seatfe/core/error.hpp"

namespace seatfe::io {

namespace {

constexpr int kMaxDepth = 256;

// The text as nlohmann's parser reads it, one character at a time, watching where each value
// starts: the first character of a scalar outside a string (" - digit t f n) and each { and [.
// The parser reads one character past a number, never past anything else, so at each SAX
// event the value's start is the last one seen.
class Tracker {
 public:
  explicit Tracker(const std::string& t) : text_(t) {}
  int next() {
    if (pos_ >= text_.size()) return std::char_traits<char>::eof();
    const char c = text_[pos_];
    watch(c);
    ++pos_;
    if (c == '\n') {
      ++line_;
      col_ = 1;
    } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      ++col_;  // a column a character, not a byte of UTF-8
    }
    return static_cast<unsigned char>(c);
  }
  /// "line:column" where the last value seen starts.
  std::string value_start() const {
    return std::to_string(start_line_) + ":" + std::to_string(start_col_);
  }
  /// "line:column" of the character at byte `at` (for the one error of a parse).
  std::string line_column(std::size_t at) const {
    int line = 1, col = 1;
    for (std::size_t i = 0; i < at && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        col = 1;
      } else if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) {
        ++col;  // a column a character, not a byte of UTF-8
      }
    }
    return std::to_string(line) + ":" + std::to_string(col);
  }

 private:
  void watch(char c) {
    if (in_string_) {
      if (escaped_)
        escaped_ = false;
      else if (c == '\\')
        escaped_ = true;
      else if (c == '"')
        in_string_ = false;
      return;
    }
    const bool starts = c == '"' || c == '-' || (c >= '0' && c <= '9') || c == 't' || c == 'f' ||
                        c == 'n' || c == '{' || c == '[';
    if (starts && !in_scalar_) {
      start_line_ = line_, start_col_ = col_;
      in_string_ = c == '"';
      in_scalar_ = c != '{' && c != '[' && c != '"';  // a number or a literal runs on
    }
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == ':' || c == ']' ||
        c == '}')
      in_scalar_ = false;
  }
  const std::string& text_;
  std::size_t pos_ = 0;
  int line_ = 1, col_ = 1;              // of the character at pos_
  int start_line_ = 1, start_col_ = 1;  // of the last value's first character
  bool in_string_ = false, escaped_ = false, in_scalar_ = false;
};

// An iterator over the text that tells the tracker of each character nlohmann's parser reads
// (its iterator input adapter advances one character at a time).
class TrackedIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  TrackedIterator(Tracker* t, const std::string* text, std::size_t pos)
      : t_(t), text_(text), pos_(pos) {}
  reference operator*() const { return (*text_)[pos_]; }
  TrackedIterator& operator++() {
    t_->next();
    ++pos_;
    return *this;
  }
  bool operator==(const TrackedIterator& o) const { return pos_ == o.pos_; }
  bool operator!=(const TrackedIterator& o) const { return pos_ != o.pos_; }

 private:
  Tracker* t_;
  const std::string* text_;
  std::size_t pos_;
};

// Builds the JsonValue tree from the parser's events.
class Builder : public nlohmann::json_sax<nlohmann::json> {
 public:
  Builder(const Tracker& t, std::string source) : t_(t), source_(std::move(source)) {}
  JsonValue result() { return std::move(root_); }

  bool null() override { return put(JsonValue()); }
  bool boolean(bool b) override { return put(JsonValue(b)); }
  bool number_integer(number_integer_t i) override { return put(JsonValue(double(i))); }
  bool number_unsigned(number_unsigned_t u) override { return put(JsonValue(double(u))); }
  bool number_float(number_float_t d, const string_t&) override { return put(JsonValue(d)); }
  bool string(string_t& s) override { return put(JsonValue(std::move(s))); }
  bool binary(binary_t&) override { return false; }  // not produced by the JSON grammar
  bool start_object(std::size_t) override { return open(true); }
  bool key(string_t& k) override {
    keys_.push_back(std::move(k));
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_array() override { return close(); }
  // `position`: the characters the parser read, the one it stopped at included (the end of the
  // text counts as one)
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 8: syntax error while
    // parsing value - ...": the reason alone, with our line and column
    if (const auto k = what.find("syntax error"); k != std::string::npos) what = what.substr(k);
    if (what.size() > 160) what = what.substr(0, 157) + "...";
    throw InputError(source_ + ":" + t_.line_column(position > 0 ? position - 1 : 0), what);
  }

 private:
  std::string here() const { return source_ + ":" + t_.value_start(); }
  bool put(JsonValue v) {
    v.where = here();
    attach(std::move(v));
    return true;
  }
  struct Open {  // a container being read
    std::string where;
    bool is_object = false;
    JsonValue::Array items;
    JsonValue::Object members;
  };
  bool open(bool is_object) {
    if (static_cast<int>(stack_.size()) >= kMaxDepth)
      throw InputError(here(), "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
    stack_.push_back(Open{here(), is_object, {}, {}});
    return true;
  }
  bool close() {
    Open o = std::move(stack_.back());
    stack_.pop_back();
    JsonValue v = o.is_object ? JsonValue(std::move(o.members)) : JsonValue(std::move(o.items));
    v.where = std::move(o.where);
    attach(std::move(v));
    return true;
  }
  void attach(JsonValue v) {
    if (stack_.empty()) {
      root_ = std::move(v);
    } else if (!stack_.back().is_object) {
      stack_.back().items.push_back(std::move(v));
    } else {
      stack_.back().members.emplace_back(std::move(keys_.back()), std::move(v));
      keys_.pop_back();
    }
  }
  const Tracker& t_;
  std::string source_;
  std::vector<Open> stack_;
  std::vector<std::string> keys_;
  JsonValue root_;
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
  Tracker tracker(text);
  Builder builder(tracker, source);
  nlohmann::json::sax_parse(TrackedIterator(&tracker, &text, 0),
                            TrackedIterator(&tracker, &text, text.size()), &builder);
  return builder.result();
}

JsonValue read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_json(ss.str(), path);
}

}  // namespace seatfe::io
