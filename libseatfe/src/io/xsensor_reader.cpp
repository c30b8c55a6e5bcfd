// XSENSOR text exports (docs/reference/physics.md "Pressure-mat data").
#include "seatfe/io/xsensor_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "seatfe/core/error.hpp"
#include "text.hpp"

namespace seatfe::io {

namespace {

std::string trim_q(const std::string& s) { return detail::trim(s, " \t\r\""); }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

/// Splits a line into fields: by commas outside quotes when the line is CSV-like (has a quote
/// or a comma), else by tabs and spaces. A field's decimal comma becomes a point.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  const bool quoted = line.find('"') != std::string::npos;
  if (quoted) {
    std::string cur;
    bool in = false;
    for (char c : line) {
      if (c == '"') {
        in = !in;
      } else if (c == ',' && !in) {
        out.push_back(trim_q(cur));
        cur.clear();
      } else {
        cur += c;
      }
    }
    out.push_back(trim_q(cur));
    for (auto& f : out) std::replace(f.begin(), f.end(), ',', '.');  // decimal commas
  } else {
    std::string cur;
    for (char c : line) {
      if (c == ',' || c == '\t' || c == ' ' || c == ';') {
        if (!cur.empty()) out.push_back(cur);
        cur.clear();
      } else {
        cur += c;
      }
    }
    if (!cur.empty()) out.push_back(cur);
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const std::string& s) { return s.empty(); }),
            out.end());
  return out;
}

// A finite number and nothing else (NaN, inf and overflowing values such as 1e400 are not).
bool number(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0' && std::isfinite(v);
}

// A mat is at most this many sensels along a side (XSENSOR mats have 48 to a few hundred).
constexpr int kMaxSide = 1024;

// Rows and Columns: a whole count from 1 to kMaxSide.
int count(const std::string& key, const std::string& v0, const std::string& where) {
  double x = 0.0;
  if (!number(v0, x) || x < 1 || x != std::floor(x) || x > kMaxSide)
    throw InputError(where, key + ": expected a whole count from 1 to " + std::to_string(kMaxSide) +
                                ", found '" + v0.substr(0, 40) + "'");
  return static_cast<int>(x);
}

// Each line without its carriage return (CRLF exports) and the first without a UTF-8 BOM.
bool next_line(std::istream& in, std::string& line, int& n) {
  if (!std::getline(in, line)) return false;
  ++n;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (n == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
  return true;
}

/// kPa per unit of the export (1 N/cm^2 = 10 kPa, docs/reference/physics.md).
bool unit_factor(const std::string& u, double& f) {
  const std::string l = lower(u);
  if (l == "n/cm2" || l == "n/cm^2") return f = 10.0, true;
  if (l == "kpa") return f = 1.0, true;
  if (l == "mmhg") return f = 0.1333224, true;
  if (l == "psi") return f = 6.894757, true;
  if (l == "n/m2" || l == "pa") return f = 1e-3, true;
  return false;
}

}  // namespace

XsensorFile read_xsensor(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, "cannot open the pressure-mat export");
  std::ostringstream ss;
  ss << file.rdbuf();
  return parse_xsensor(ss.str(), path);
}

namespace {

/// One line's key (lower case, without its colon) and its values: `"Key:","value",...` (the
/// CSV variant) or `Key: value, ...`; an empty key where the line has none.
struct KeyLine {
  std::string key, value;
  std::vector<std::string> values;
  std::string first() const { return values.empty() ? "" : values[0]; }
};

KeyLine key_line(const std::string& line, const std::string& t) {
  KeyLine k;
  if (line.find('"') != std::string::npos) {
    auto fs = fields(line);
    const auto colon = fs.empty() ? std::string::npos : fs[0].find(':');
    if (colon != std::string::npos) {
      k.key = lower(trim_q(fs[0].substr(0, colon)));
      k.values.assign(fs.begin() + 1, fs.end());
      k.value = k.values.empty() ? "" : k.values[0];
    }
  } else {
    const auto colon = t.find(':');
    k.key = colon == std::string::npos ? "" : lower(trim_q(t.substr(0, colon)));
    k.value = colon == std::string::npos ? "" : trim_q(t.substr(colon + 1));
    k.values = fields(k.value);
  }
  return k;
}

/// The export read line by line: the file's header (units, threshold), each frame's header
/// and its sensel block.
class XsensorParser {
 public:
  XsensorParser(const std::string& text, const std::string& path) : in_(text), path_(path) {}

  XsensorFile parse() {
    std::string line;
    while (next_line(in_, line, n_)) {
      const std::string t = trim_q(line);
      if (t.empty()) continue;
      const KeyLine k = key_line(line, t);
      if (k.key == "sensels")
        sensels();
      else
        header(k);
    }
    f_.threshold_kpa = raw_threshold_ * f_.to_kpa;
    if (f_.frames.empty()) throw InputError(path_, "no frame with 'Sensels:' found");
    return f_;
  }

 private:
  std::string where() const { return path_ + ":" + std::to_string(n_); }
  [[noreturn]] void expected(const std::string& what, const std::string& found) const {
    throw InputError(where(), what + ", found '" + found.substr(0, 40) + "'");
  }

  /// a header line of the file or of the frame; unknown keys are skipped
  void header(const KeyLine& k) {
    const std::string v0 = k.first();
    double x = 0.0;
    if (k.key == "units") {
      f_.units = v0;
      if (!unit_factor(v0, f_.to_kpa)) expected("Units: expected N/cm2, kPa, mmHg, PSI or Pa", v0);
    } else if (k.key == "threshold") {
      if (!number(v0, raw_threshold_) || raw_threshold_ < 0.0)
        expected("Threshold: expected a number >= 0", v0);
    } else if (k.key == "frame") {
      start_frame(v0);
    } else if (k.key == "date") {
      cur_.date = k.value;
    } else if (k.key == "time") {
      cur_.time = k.value;
    } else if (k.key == "sensor") {
      cur_.sensor = k.value;
    } else if (k.key == "rows") {
      rows_ = count("Rows", v0, where());
    } else if (k.key == "columns") {
      cols_ = count("Columns", v0, where());
    } else if (k.key.rfind("sensel width", 0) == 0) {
      if (!number(v0, width_cm_) || !(width_cm_ > 0))
        expected("Sensel Width (cm): expected a number > 0", v0);
    } else if (k.key.rfind("contact area", 0) == 0) {
      if (number(v0, x)) cur_.declared_contact_area_mm2 = x * 100.0;  // cm^2 -> mm^2
    } else if (k.key.rfind("peak pressure", 0) == 0) {
      if (number(v0, x)) cur_.declared_peak_kpa = x * f_.to_kpa;
    }
  }

  /// a new frame: its number as the export gives it, a count in file order where it has none
  void start_frame(const std::string& v0) {
    cur_ = RecordedMap{};
    double x = 0.0;
    const bool numbered = number(v0, x);
    if (numbered && !(x >= 0 && x <= 2e9 && x == std::floor(x)))
      expected("Frame: expected a frame number from 0 to 2e9", v0);
    cur_.frame = numbered ? static_cast<int>(x) : static_cast<int>(f_.frames.size() + 1);
    rows_ = cols_ = 0;
    width_cm_ = 0.0;
    have_frame_ = true;
  }

  /// the frame's Rows lines of Columns values each, in the export's unit
  void sensels() {
    if (!have_frame_) have_frame_ = true, cur_.frame = static_cast<int>(f_.frames.size() + 1);
    if (rows_ < 1 || cols_ < 1)
      throw InputError(where(), "Sensels: the frame has no Rows and Columns lines before it");
    const double pitch = width_cm_ > 0 ? 10.0 * width_cm_ : 12.7;  // cm -> mm
    cur_.map = measure::PressureMap(rows_, cols_, pitch);
    std::string line;
    for (int r = 0; r < rows_; ++r) {
      if (!next_line(in_, line, n_))
        throw InputError(path_ + ":" + std::to_string(n_ + 1),
                         "expected " + std::to_string(rows_) +
                             " sensel rows, the file ends after " + std::to_string(r));
      const auto vals = fields(line);
      if (static_cast<int>(vals.size()) != cols_)
        throw InputError(where(), "expected " + std::to_string(cols_) + " sensel values, found " +
                                      std::to_string(vals.size()));
      for (int c = 0; c < cols_; ++c) {
        double x = 0.0;
        if (!number(vals[std::size_t(c)], x))
          throw InputError(where(), "sensel " + std::to_string(c + 1) + ": '" +
                                        vals[std::size_t(c)].substr(0, 40) +
                                        "' is not a finite number");
        cur_.map.at(r, c) = x * f_.to_kpa;
      }
    }
    f_.frames.push_back(cur_);
    have_frame_ = false;
  }

  std::istringstream in_;
  const std::string& path_;
  XsensorFile f_;
  RecordedMap cur_;
  int n_ = 0, rows_ = 0, cols_ = 0;
  double width_cm_ = 0.0, raw_threshold_ = 0.0;
  bool have_frame_ = false;
};

}  // namespace

XsensorFile parse_xsensor(const std::string& text, const std::string& path) {
  return XsensorParser(text, path).parse();
}

}  // namespace seatfe::io
