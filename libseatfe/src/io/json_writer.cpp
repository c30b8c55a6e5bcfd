#include "seatfe/io/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace seatfe::io {

// A JSON string (RFC 8259) by nlohmann/json: quotes, backslashes and control characters escaped,
// bytes that are not UTF-8 replaced by U+FFFD, so the file stays valid JSON whatever a name holds.
std::string JsonWriter::escape(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void JsonWriter::prefix(const std::string& key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ << ",";
    first_.back() = false;
    out_ << "\n" << std::string(2 * first_.size(), ' ');
  }
  if (!key.empty()) out_ << escape(key) << ": ";
}

JsonWriter& JsonWriter::begin_object(const std::string& key) {
  prefix(key);
  out_ << "{";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ << "\n" << std::string(2 * first_.size(), ' ');
  out_ << "}";
  if (first_.empty()) out_ << "\n";
  return *this;
}
JsonWriter& JsonWriter::begin_array(const std::string& key) {
  prefix(key);
  out_ << "[";
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ << "\n" << std::string(2 * first_.size(), ' ');
  out_ << "]";
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& key, double v) {
  prefix(key);
  if (!std::isfinite(v)) {
    out_ << "null";
  } else {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    out_ << b;
  }
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& key, long v) {
  prefix(key);
  out_ << v;
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& key, bool v) {
  prefix(key);
  out_ << (v ? "true" : "false");
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& key, const std::string& v) {
  prefix(key);
  out_ << escape(v);
  return *this;
}

JsonWriter& JsonWriter::raw(const std::string& json) {
  prefix("");
  out_ << json;
  return *this;
}

}  // namespace seatfe::io
