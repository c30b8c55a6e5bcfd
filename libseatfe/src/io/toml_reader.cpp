// TOML subset reader (TOML v1.0.0 grammar for the parts used; docs/user-guide.md).
#include "seatfe/io/toml_reader.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "seatfe/core/error.hpp"
#include "text.hpp"

namespace seatfe::io {

namespace {

using detail::trim;

bool bare_key(const std::string& k) {
  if (k.empty()) return false;
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

/// The line without its comment (a '#' outside a string).
std::string strip_comment(const std::string& line) {
  bool in = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"' && (i == 0 || line[i - 1] != '\\')) in = !in;
    if (line[i] == '#' && !in) return line.substr(0, i);
  }
  return line;
}

// Digits of `digit` with single underscores between them (TOML v1.0.0, "Integer"): advances
// `i` past them; false when there is none or an underscore is not between two digits.
bool digits(const std::string& s, std::size_t& i, int (*digit)(int)) {
  const std::size_t b = i;
  while (i < s.size() && (digit(static_cast<unsigned char>(s[i])) || s[i] == '_')) {
    if (s[i] == '_' &&
        (i == b || i + 1 >= s.size() || !digit(static_cast<unsigned char>(s[i + 1]))))
      return false;
    ++i;
  }
  return i > b;
}

// A number as TOML v1.0.0 writes it: decimal integers and floats (no leading zeros, no bare
// point, underscores only between digits), 0x / 0o / 0b integers; inf and nan are refused here,
// no seatfe value can be infinite.
bool parse_number(const std::string& s, double& out) {
  std::size_t i = 0;
  std::string t;
  auto plain = [](const std::string& a) {
    std::string r;
    for (char c : a)
      if (c != '_') r += c;
    return r;
  };
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'o' || s[1] == 'b')) {
    const int base = s[1] == 'x' ? 16 : s[1] == 'o' ? 8 : 2;
    i = 2;
    auto ok = base == 16  ? +[](int c) { return std::isxdigit(c); }
              : base == 8 ? +[](int c) { return c >= '0' && c <= '7' ? 1 : 0; }
                          : +[](int c) { return c == '0' || c == '1' ? 1 : 0; };
    if (!digits(s, i, ok) || i != s.size()) return false;
    out = static_cast<double>(std::strtoull(plain(s.substr(2)).c_str(), nullptr, base));
    return std::isfinite(out);
  }
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t int_start = i;
  auto dec = +[](int c) { return std::isdigit(c); };
  if (!digits(s, i, dec)) return false;
  if (s[int_start] == '0' && i - int_start > 1) return false;  // leading zero
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits(s, i, dec)) return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits(s, i, dec)) return false;
  }
  if (i != s.size()) return false;
  t = plain(s);
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end && *end == '\0' && std::isfinite(out);
}

// A line cut for an error message: the start of a long line is enough to find it.
std::string shown(const std::string& s) { return s.size() <= 80 ? s : s.substr(0, 77) + "..."; }

}  // namespace

TomlDocument parse_toml(const std::string& text, const std::string& source) {
  TomlDocument doc;
  doc.source = source;
  std::istringstream in(text);
  std::string raw, table;
  int n = 0;
  while (std::getline(in, raw)) {
    ++n;
    const std::string where = source + ":" + std::to_string(n);
    const std::string line = trim(strip_comment(raw));
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3 || line[1] == '[')
        throw InputError(
            where, "expected a table header [name] or [name.sub], found '" + shown(line) + "'");
      table = trim(line.substr(1, line.size() - 2));
      std::size_t pos = 0;
      while (pos <= table.size()) {
        const std::size_t d = table.find('.', pos);
        if (!bare_key(table.substr(pos, d == std::string::npos ? std::string::npos : d - pos)))
          throw InputError(where, "bad table name '" + shown(table) + "'");
        if (d == std::string::npos) break;
        pos = d + 1;
      }
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw InputError(where, "expected key = value, found '" + shown(line) + "'");
    const std::string key = trim(line.substr(0, eq));
    const std::string val = trim(line.substr(eq + 1));
    if (!bare_key(key))
      throw InputError(where, "bad key '" + shown(key) + "' (letters, digits, _ and -)");
    const std::string full = table.empty() ? key : table + "." + key;
    if (doc.values.count(full))
      throw InputError(where, "key '" + full + "' is defined twice (first on line " +
                                  std::to_string(doc.values[full].line) + ")");
    TomlValue v;
    v.line = n;
    double x = 0.0;
    if (val.size() >= 2 && val.front() == '"' && val.back() == '"') {
      std::string s;
      for (std::size_t i = 1; i + 1 < val.size(); ++i) {
        if (val[i] == '\\' && i + 2 < val.size()) {
          const char c = val[++i];
          s += c == 'n' ? '\n' : c == 't' ? '\t' : c;
        } else {
          s += val[i];
        }
      }
      v.v = s;
    } else if (val == "true" || val == "false") {
      v.v = val == "true";
    } else if (val.size() >= 2 && val.front() == '[' && val.back() == ']') {
      std::vector<double> a;
      std::stringstream ss(val.substr(1, val.size() - 2));
      std::string item;
      while (std::getline(ss, item, ',')) {
        item = trim(item);
        if (item.empty()) continue;
        if (!parse_number(item, x))
          throw InputError(
              where, shown(full) + ": array items must be numbers, found '" + shown(item) + "'");
        a.push_back(x);
      }
      v.v = a;
    } else if (parse_number(val, x)) {
      v.v = x;
    } else {
      throw InputError(where, shown(full) +
                                  ": expected a number (TOML v1.0.0), a \"string\", true/false "
                                  "or an array, found '" +
                                  shown(val) + "'");
    }
    doc.values[full] = v;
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
