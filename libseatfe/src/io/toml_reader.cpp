// TOML files through toml++ (TOML v1.0.0; docs/user-guide.md "Scenario files"), flattened into
// dotted keys with the line of each value.
#include "seatfe/io/toml_reader.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <unordered_map>

#define TOML_HEADER_ONLY 1
#define TOML_ENABLE_FORMATTERS 0
#include <toml++/toml.h>

#include "seatfe/core/error.hpp"

namespace seatfe::io {

namespace {

// A key or text cut for an error message: the start of a long one is enough to find it.
std::string shown(std::string_view s) {
  return s.size() <= 80 ? std::string(s) : std::string(s.substr(0, 77)) + "...";
}

std::string at_line(const std::string& source, const toml::node& n) {
  return source + ":" + std::to_string(n.source().begin.line);
}

// toml++ 3.3 (Debian 12) reaches __builtin_unreachable when it asks whether certain non-ASCII
// characters are whitespace, which it does after a value, in a bare word or after a line-ending
// backslash (its issues 190 and 295, fixed after 3.3; U+00A1..U+0499 among them). So toml++ never
// sees a character that is not ASCII: each distinct one becomes a character of the private use
// area (U+E000 + k, which toml++ classifies safely), and the strings and keys it returns are
// mapped back. The text is checked to be UTF-8 first.
class StandIns {
 public:
  StandIns(const std::string& text, const std::string& source) : source_(source) {
    int line = 1;
    for (std::size_t i = 0; i < text.size();) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      if (c == '\n') ++line;
      if (c < 0x80) {
        ascii_ += text[i++];
        continue;
      }
      const std::size_t n = sequence_length(text, i);
      if (n == 0) throw InputError(source + ":" + std::to_string(line), "the text is not UTF-8");
      ascii_ += stand_in(text.substr(i, n), line);
      i += n;
    }
  }
  const std::string& text() const { return ascii_; }
  /// A string toml++ returned, with the original characters back.
  std::string restore(std::string_view s) const {
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
      const auto c = static_cast<unsigned char>(s[i]);
      if ((c == 0xEE || c == 0xEF) && i + 2 < s.size()) {  // U+E000..U+FFFF: three bytes
        const std::uint32_t cp =
            ((c & 0x0Fu) << 12) | ((s[i + 1] & 0x3Fu) << 6) | (s[i + 2] & 0x3Fu);
        if (cp >= kBase && cp - kBase < originals_.size()) {
          out += originals_[cp - kBase];
          i += 3;
          continue;
        }
      }
      out += s[i++];
    }
    return out;
  }

 private:
  static constexpr std::uint32_t kBase = 0xE000, kCount = 0x1900;  // U+E000..U+F8FF
  // RFC 3629: the length of the UTF-8 sequence at i, 0 when it is not one (overlong forms,
  // surrogates and code points past U+10FFFF included).
  static std::size_t sequence_length(const std::string& t, std::size_t i) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(t[i + k]); };
    const auto cont = [&](std::size_t k) { return i + k < t.size() && (b(k) & 0xC0) == 0x80; };
    const unsigned char c = b(0);
    if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
    if (c >= 0xE0 && c <= 0xEF) {
      if (!cont(1) || !cont(2)) return 0;
      if ((c == 0xE0 && b(1) < 0xA0) || (c == 0xED && b(1) > 0x9F)) return 0;
      return 3;
    }
    if (c >= 0xF0 && c <= 0xF4) {
      if (!cont(1) || !cont(2) || !cont(3)) return 0;
      if ((c == 0xF0 && b(1) < 0x90) || (c == 0xF4 && b(1) > 0x8F)) return 0;
      return 4;
    }
    return 0;
  }
  std::string stand_in(const std::string& original, int line) {
    auto [it, added] = index_.emplace(original, originals_.size());
    if (added) {
      if (originals_.size() == kCount)
        throw InputError(source_ + ":" + std::to_string(line),
                         "more than 6400 distinct characters that are not ASCII");
      originals_.push_back(original);
    }
    const std::size_t k = it->second;
    const std::uint32_t cp = kBase + static_cast<std::uint32_t>(k);
    return {static_cast<char>(0xE0 | (cp >> 12)), static_cast<char>(0x80 | ((cp >> 6) & 0x3F)),
            static_cast<char>(0x80 | (cp & 0x3F))};
  }
  std::string source_, ascii_;
  std::vector<std::string> originals_;                  // by stand-in, from U+E000
  std::unordered_map<std::string, std::size_t> index_;  // original -> its stand-in's number
};

// A number, a string, a boolean or an array of numbers as a TomlValue; anything else (dates,
// arrays of strings or tables) is refused with the key and its line.
TomlValue value_of(const std::string& source, const std::string& key, const toml::node& n,
                   const StandIns& m) {
  TomlValue v;
  v.line = static_cast<int>(n.source().begin.line);
  const auto finite = [&](double x) {
    if (!std::isfinite(x))
      throw InputError(at_line(source, n), shown(key) + ": expected a finite number");
    return x;
  };
  if (const auto* i = n.as_integer()) {
    v.v = static_cast<double>(i->get());
  } else if (const auto* f = n.as_floating_point()) {
    v.v = finite(f->get());
  } else if (const auto* s = n.as_string()) {
    v.v = m.restore(s->get());
  } else if (const auto* b = n.as_boolean()) {
    v.v = b->get();
  } else if (const auto* a = n.as_array()) {
    std::vector<double> xs;
    for (const auto& item : *a) {
      if (const auto* ii = item.as_integer())
        xs.push_back(static_cast<double>(ii->get()));
      else if (const auto* ff = item.as_floating_point())
        xs.push_back(finite(ff->get()));
      else
        throw InputError(at_line(source, item), shown(key) + ": array items must be numbers");
    }
    v.v = std::move(xs);
  } else {
    throw InputError(at_line(source, n),
                     shown(key) +
                         ": expected a number, a \"string\", true/false or an array of "
                         "numbers (dates and times are not used by seatfe)");
  }
  return v;
}

void flatten(const std::string& source, const toml::table& t, const std::string& prefix,
             const StandIns& m, TomlDocument& doc) {
  for (const auto& [k, node] : t) {
    const std::string key = prefix.empty() ? m.restore(k.str()) : prefix + "." + m.restore(k.str());
    if (const auto* sub = node.as_table())
      flatten(source, *sub, key, m, doc);
    else
      doc.values[key] = value_of(source, key, node, m);
  }
}

}  // namespace

TomlDocument parse_toml(const std::string& text, const std::string& source) {
  TomlDocument doc;
  doc.source = source;
  const StandIns m(text, source);
  try {
    const toml::table t = toml::parse(m.text(), source);
    flatten(source, t, "", m, doc);
  } catch (const toml::parse_error& e) {
    throw InputError(source + ":" + std::to_string(e.source().begin.line),
                     shown(m.restore(e.description())) + " (TOML v1.0.0)");
  }
  return doc;
}

std::string TomlDocument::where(const std::string& key) const {
  std::string w = source;
  if (const auto it = values.find(key); it != values.end())
    w.append(":").append(std::to_string(it->second.line));
  return w;
}

TomlDocument read_toml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_toml(ss.str(), path);
}

namespace {
std::string at(const TomlDocument& d, const TomlValue& v) {
  return d.source + ":" + std::to_string(v.line);
}
}  // namespace

double TomlDocument::number(const std::string& key) const {
  const auto it = values.find(key);
  if (it == values.end()) throw InputError(source, "missing key '" + key + "' (a number)");
  if (const double* d = std::get_if<double>(&it->second.v)) return *d;
  throw InputError(at(*this, it->second), key + ": expected a number");
}
double TomlDocument::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}
std::string TomlDocument::string(const std::string& key, const std::string& fallback) const {
  const auto it = values.find(key);
  if (it == values.end()) return fallback;
  if (const std::string* s = std::get_if<std::string>(&it->second.v)) return *s;
  throw InputError(at(*this, it->second), key + ": expected a \"string\"");
}
bool TomlDocument::boolean(const std::string& key, bool fallback) const {
  const auto it = values.find(key);
  if (it == values.end()) return fallback;
  if (const bool* b = std::get_if<bool>(&it->second.v)) return *b;
  throw InputError(at(*this, it->second), key + ": expected true or false");
}
void TomlDocument::only(const std::vector<std::string>& known) const {
  for (const auto& [k, v] : values) {
    bool ok = false;
    for (const auto& q : known) ok = ok || q == k;
    if (!ok) {
      std::string list;
      for (const auto& q : known) list += (list.empty() ? "" : ", ") + q;
      throw InputError(at(*this, v), "unknown key '" + shown(k) + "' (known: " + list + ")");
    }
  }
}

}  // namespace seatfe::io
