// Foam curve files (data/foam/README.md).
#include "seatfe/io/foam_curve_file.hpp"

#include <cstdlib>
#include <fstream>

#include "seatfe/core/error.hpp"
#include "text.hpp"

namespace seatfe::io {

namespace {

using detail::trim;
}  // namespace

FoamCurveFile read_foam_curve(const std::string& path, Id curve_id) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the foam curve file");
  FoamCurveFile f;
  f.path = path;
  f.curve.id = curve_id;
  std::string line;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    const std::string where = path + ":" + std::to_string(n);
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const std::string body = trim(t.substr(1));
      if (body.rfind("status:", 0) == 0) {  // its first word; the rest is a comment
        const std::string v = trim(body.substr(7));
        f.status = v.substr(0, v.find_first_of(" \t("));
      }
      if (body.rfind("source:", 0) == 0) f.source = trim(body.substr(7));
      continue;
    }
    if (!header) {
      if (t != "strain,stress_kPa")
        throw InputError(where,
                         "expected the column header 'strain,stress_kPa', found '" + t + "'");
      header = true;
      continue;
    }
    const auto comma = t.find(',');
    char* e1 = nullptr;
    char* e2 = nullptr;
    const std::string a = comma == std::string::npos ? t : trim(t.substr(0, comma));
    const std::string b = comma == std::string::npos ? "" : trim(t.substr(comma + 1));
    const double strain = std::strtod(a.c_str(), &e1);
    const double stress = std::strtod(b.c_str(), &e2);
    if (comma == std::string::npos || a.empty() || b.empty() || *e1 || *e2)
      throw InputError(where, "expected 'strain,stress_kPa' as two numbers, found '" + t + "'");
    if (strain <= 0.0 || strain >= 1.0 || stress < 0.0)
      throw InputError(where, "expected 0 < strain < 1 and stress >= 0, found '" + t + "'");
    if (!f.curve.a.empty() && strain <= f.curve.a.back())
      throw InputError(where, "strain " + a + " does not increase");
    f.curve.a.push_back(strain);
    f.curve.o.push_back(stress * 1e-3);  // kPa -> MPa
  }
  if (!header) throw InputError(path, "no 'strain,stress_kPa' header: not a foam curve file");
  if (f.curve.a.size() < 2) throw InputError(path, "a foam curve needs at least two points");
  if (f.status != "measured" && f.status != "estimated")
    throw InputError(path, "header line '# status: measured' or '# status: estimated' missing");
  f.curve.title = "foam " + path.substr(path.find_last_of('/') + 1);
  return f;
}

}  // namespace seatfe::io
