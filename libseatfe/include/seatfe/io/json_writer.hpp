#pragma once
// A small streaming JSON writer (objects, arrays, numbers, strings) with indentation.
#include <ostream>
#include <string>
#include <vector>

namespace seatfe::io {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  JsonWriter& begin_object(const std::string& key = "");
  JsonWriter& end_object();
  JsonWriter& begin_array(const std::string& key = "");
  JsonWriter& end_array();
  JsonWriter& value(const std::string& key, double v);
  JsonWriter& value(const std::string& key, long v);
  JsonWriter& value(const std::string& key, int v) { return value(key, static_cast<long>(v)); }
  JsonWriter& value(const std::string& key, bool v);
  JsonWriter& value(const std::string& key, const std::string& v);
  JsonWriter& value(const std::string& key, const char* v) { return value(key, std::string(v)); }
  JsonWriter& value(double v) { return value("", v); }
  /// An array element written as given (already valid JSON, e.g. "1, 2, 3" inside an array).
  JsonWriter& raw(const std::string& json);
  static std::string escape(const std::string& s);

 private:
  void prefix(const std::string& key);
  std::ostream& out_;
  std::vector<bool> first_;
};

}  // namespace seatfe::io
