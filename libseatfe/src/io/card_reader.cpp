#include "card_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "seatfe/core/error.hpp"

namespace seatfe::io::detail {

namespace fs = std::filesystem;

namespace {
std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}
std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

void load(const std::string& path, const std::string* text, std::vector<Line>& out,
          std::vector<std::string>& stack, const std::string& from) {
  std::string canon = text ? path : fs::weakly_canonical(fs::path(path)).string();
  if (std::find(stack.begin(), stack.end(), canon) != stack.end())
    throw InputError(from, "*INCLUDE: '" + path + "' includes itself (cycle)");
  if (stack.size() > 32) throw InputError(from, "*INCLUDE: nesting deeper than 32 files");
  std::string content;
  if (text) {
    content = *text;
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      if (from.empty()) throw InputError(path, "cannot open the deck");
      throw InputError(from, "*INCLUDE: cannot open '" + path + "'");
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    content = ss.str();
  }
  stack.push_back(canon);
  std::istringstream in(content);
  std::string raw;
  int n = 0;
  bool pending_include = false;
  std::string include_where;
  while (std::getline(in, raw)) {
    ++n;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (raw.find('\t') != std::string::npos) std::replace(raw.begin(), raw.end(), '\t', ' ');
    if (!raw.empty() && raw[0] == '$') continue;
    const std::string t = trim(raw);
    Line line{raw, path, n};
    if (t.empty()) {  // blank cards matter for titles (a blank *PART heading)
      if (!pending_include) out.push_back(std::move(line));
      continue;
    }
    if (pending_include) {
      if (t[0] == '*') throw InputError(include_where, "*INCLUDE: expected a file name");
      fs::path inc(t);
      if (inc.is_relative() && !text)
        inc = fs::path(path).parent_path() / inc;
      else if (inc.is_relative())
        inc = fs::current_path() / inc;
      load(inc.string(), nullptr, out, stack, line.where());
      pending_include = false;
      continue;
    }
    if (t[0] == '*') {
      const std::string kw = upper(t.substr(1, t.find_first_of(" ,") - 1));
      if (kw == "INCLUDE") {
        pending_include = true;
        include_where = line.where();
        continue;
      }
      if (kw == "END") break;
    }
    out.push_back(std::move(line));
  }
  if (pending_include) throw InputError(include_where, "*INCLUDE: expected a file name");
  stack.pop_back();
}
}  // namespace

std::vector<Line> load_lines(const std::string& path, const std::string* text) {
  std::vector<Line> out;
  std::vector<std::string> stack;
  load(path, text, out, stack, "");
  return out;
}

Card::Card(const Line& line, const std::string& keyword, std::vector<int> widths,
           std::vector<std::string> names)
    : line_(&line), keyword_(keyword), names_(std::move(names)) {
  const std::string& s = line.text;
  if (s.find(',') != std::string::npos) {
    std::string f;
    std::istringstream in(s);
    while (std::getline(in, f, ',')) fields_.push_back(trim(f));
    if (!s.empty() && s.back() == ',') fields_.push_back("");
  } else {
    std::size_t pos = 0;
    for (int w : widths) {
      if (pos >= s.size()) break;
      fields_.push_back(trim(s.substr(pos, static_cast<std::size_t>(w))));
      pos += static_cast<std::size_t>(w);
    }
  }
}

void Card::fail(int k, const std::string& what) const {
  std::ostringstream m;
  m << "*" << keyword_ << " field " << (k + 1);
  if (k < static_cast<int>(names_.size())) m << " (" << names_[k] << ")";
  m << ": " << what;
  throw InputError(line_->where(), m.str());
}

bool Card::blank(int k) const {
  return k >= static_cast<int>(fields_.size()) || fields_[k].empty();
}

std::string Card::text(int k) const { return blank(k) ? std::string() : fields_[k]; }

double Card::real(int k, double def) const {
  if (blank(k)) return def;
  const std::string& f = fields_[k];
  double v = 0.0;
  std::string g = f;
  // Fortran-style exponents: 1.5-3 means 1.5e-3, D for double precision
  for (auto& c : g)
    if (c == 'd' || c == 'D') c = 'e';
  auto [p, ec] = std::from_chars(g.data(), g.data() + g.size(), v);
  if (ec == std::errc() && p != g.data() + g.size()) {
    const std::size_t i = static_cast<std::size_t>(p - g.data());
    if ((g[i] == '-' || g[i] == '+') && i > 0) {
      std::string h = g.substr(0, i) + "e" + g.substr(i);
      auto [p2, ec2] = std::from_chars(h.data(), h.data() + h.size(), v);
      if (ec2 == std::errc() && p2 == h.data() + h.size()) return v;
    }
  }
  if (ec != std::errc() || p != g.data() + g.size() || !std::isfinite(v))
    fail(k, "'" + f + "' is not a number");
  return v;
}

Id Card::integer(int k, Id def) const {
  if (blank(k)) return def;
  const std::string& f = fields_[k];
  Id v = 0;
  auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || p != f.data() + f.size()) {
    // accept integral reals such as "1." or "2.0"
    double d = real(k);
    if (d != static_cast<double>(static_cast<Id>(d))) fail(k, "'" + f + "' is not an integer");
    return static_cast<Id>(d);
  }
  return v;
}

double Card::real_required(int k) const {
  if (blank(k)) fail(k, "missing (the card is truncated or the field is blank)");
  return real(k);
}

Id Card::integer_required(int k) const {
  if (blank(k)) fail(k, "missing (the card is truncated or the field is blank)");
  return integer(k);
}

}  // namespace seatfe::io::detail
