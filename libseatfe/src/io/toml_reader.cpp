// TOML files through toml++ (TOML v1.0.0; docs/user-guide.md "Scenario files"), flattened into
// dotted keys with the line of each value.
#include "seatfe/io/toml_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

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

// A number, a string, a boolean or an array of numbers as a TomlValue; anything else (dates,
// arrays of strings or tables) is refused with the key and its line.
TomlValue value_of(const std::string& source, const std::string& key, const toml::node& n) {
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
    v.v = s->get();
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
             TomlDocument& doc) {
  for (const auto& [k, node] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = node.as_table())
      flatten(source, *sub, key, doc);
    else
      doc.values[key] = value_of(source, key, node);
  }
}

}  // namespace

TomlDocument parse_toml(const std::string& text, const std::string& source) {
  TomlDocument doc;
  doc.source = source;
  try {
    const toml::table t = toml::parse(text, source);
    flatten(source, t, "", doc);
  } catch (const toml::parse_error& e) {
    throw InputError(source + ":" + std::to_string(e.source().begin.line),
                     shown(e.description()) + " (TOML v1.0.0)");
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
