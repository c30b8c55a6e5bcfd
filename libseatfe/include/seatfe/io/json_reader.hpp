#pragma once
// A JSON reader (RFC 8259, by nlohmann/json) for frames and results: every value keeps the line
// and column where it starts. Errors are InputError naming the source, line and column.
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace seatfe::io {

class JsonValue {
 public:
  using Array = std::vector<JsonValue>;
  using Object = std::vector<std::pair<std::string, JsonValue>>;  ///< in file order

  JsonValue() = default;
  explicit JsonValue(std::variant<std::monostate, bool, double, std::string, Array, Object> v)
      : v_(std::move(v)) {}

  bool is_null() const { return v_.index() == 0; }
  bool is_number() const { return v_.index() == 2; }
  bool is_string() const { return v_.index() == 3; }
  bool is_array() const { return v_.index() == 4; }
  bool is_object() const { return v_.index() == 5; }

  /// Typed access; `what` names the value in the InputError thrown on a type mismatch.
  double number(const std::string& what) const;
  const std::string& string(const std::string& what) const;
  const Array& array(const std::string& what) const;
  const Object& object(const std::string& what) const;
  /// Member of an object, or nullptr.
  const JsonValue* find(const std::string& key) const;

  std::string where;  ///< "source:line:column" of the value, for messages

 private:
  std::variant<std::monostate, bool, double, std::string, Array, Object> v_;
};

/// Parses `text`; `source` (a file name) prefixes every error. Throws InputError.
JsonValue parse_json(const std::string& text, const std::string& source);

/// Reads and parses a file. Throws InputError (also when the file cannot be read).
JsonValue read_json_file(const std::string& path);

}  // namespace seatfe::io
