#include "options.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>

#include "args.hpp"
#include "exit_codes.hpp"
#include "lcm_publisher.hpp"

namespace seatfe::cli {

CLI::Validator finite() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        return finite_number(s) ? "" : "expected a number, got '" + s + "'";
      },
      "");
}

CLI::Validator whole_in(long lo, long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        long n = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), n);
        if (!s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && n >= lo && n <= hi)
          return "";
        return "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
               ", got '" + s + "'";
      },
      "");
}

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        const auto d = finite_number(s);
        if (d && *d >= lo && *d <= hi) return "";
        char range[64];
        std::snprintf(range, sizeof range, "%g to %g", lo, hi);
        return std::string("expected ") + range + ", got '" + s + "'";
      },
      "");
}

CLI::Validator one_of(const std::string& a, const std::string& b) {
  return CLI::Validator(
      [a, b](std::string& v) -> std::string {
        return v == a || v == b ? "" : "expected " + a + " or " + b + ", got '" + v + "'";
      },
      "");
}

CLI::Validator lcm_url() {
  return CLI::Validator([](std::string& u) { return check_lcm_url(u); }, "");
}

namespace {

constexpr std::size_t kWidth = 92, kColumn = 24;

// `text` in lines of at most kWidth columns, each after `indent` spaces but the first line,
// which starts at column `first`.
std::string wrapped(const std::string& text, std::size_t indent, std::size_t first) {
  std::string out, line;
  std::size_t at = first;
  std::istringstream words(text);
  for (std::string w; words >> w;) {
    if (!line.empty() && at + line.size() + 1 + w.size() > kWidth) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
      at = indent;
    }
    line += (line.empty() ? "" : " ") + w;
  }
  return out + line;
}

// Help as the commands have always printed it: usage, the description, then each option with
// what it takes, its line of help wrapped under it and its default.
class Help : public CLI::Formatter {
 public:
  std::string make_usage(const CLI::App* app, std::string) const override {
    std::string pos;
    for (const CLI::Option* o : app->get_options())
      if (o->get_positional()) pos += " " + o->get_type_name();
    return "usage: " + app->get_name() + pos + " [options]\n\n";
  }
  std::string make_description(const CLI::App* app) const override {
    return wrapped(app->get_description(), 0, 0) + "\n\n";
  }
  std::string make_footer(const CLI::App* app) const override {
    std::string out, text = app->get_footer();
    for (std::size_t b = 0; b < text.size();) {  // paragraph by paragraph
      std::size_t e = text.find("\n\n", b);
      if (e == std::string::npos) e = text.size();
      out += "\n" + wrapped(text.substr(b, e - b), 0, 0) + "\n";
      b = e + 2;
    }
    return out;
  }
  std::string make_option(const CLI::Option* o, bool positional) const override {
    if (positional) return "";
    std::string head = "  " + o->get_name();
    if (o->get_expected_max() != 0) head += " " + o->get_type_name();
    std::string desc = o->get_description();
    if (o->get_required()) desc += " (required)";
    if (o->get_expected_max() != 0 && !o->get_default_str().empty() && o->get_default_str() != "[]")
      desc += " (default " + o->get_default_str() + ")";
    if (head.size() + 1 > kColumn)
      return head + "\n" + std::string(kColumn, ' ') + wrapped(desc, kColumn, kColumn) + "\n";
    return head + std::string(kColumn - head.size(), ' ') + wrapped(desc, kColumn, kColumn) + "\n";
  }
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode) const override {
    return make_usage(app, name) + make_description(app) +
           make_groups(app, CLI::AppFormatMode::Normal) + make_footer(app);
  }
  std::string make_group(std::string group, bool positional,
                         std::vector<const CLI::Option*> opts) const override {
    std::string out = positional ? "" : (group == "Options" ? "options" : group) + ":\n";
    for (const CLI::Option* o : opts) out += make_option(o, positional);
    return out;
  }
};

}  // namespace

std::unique_ptr<CLI::App> make_app(const std::string& command, const std::string& description) {
  auto app = std::make_unique<CLI::App>(description, command);
  app->formatter(std::make_shared<Help>());
  app->set_help_flag("--help,-h", "this text");
  app->allow_extras();  // named below, in the order given
  app->option_defaults()->always_capture_default();
  return app;
}

int parse(CLI::App& app, const std::vector<std::string>& args,
          const std::function<std::string(const std::string&)>& hint) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them backwards
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return kOk;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (%s --help)\n", app.get_name().c_str(), e.what(),
                 app.get_name().c_str());
    return kUsage;
  }
  const std::vector<std::string> extra = app.remaining();
  for (const std::string& a : args)  // the first one given that no option took
    if (std::find(extra.begin(), extra.end(), a) != extra.end()) {
      const std::string why = hint ? hint(a) : "";
      std::fprintf(stderr, "%s: %s %s%s (%s --help)\n", app.get_name().c_str(),
                   a.rfind('-', 0) == 0 ? "unknown option" : "unexpected argument", a.c_str(),
                   why.empty() ? "" : (" (" + why + ")").c_str(), app.get_name().c_str());
      return kUsage;
    }
  return -1;
}

void add_lcm_options(CLI::App& app, LcmOptions& o) {
  app.add_option("--lcm", o.url,
                 "publish live over LCM; loopback only: memq://, file://LOG?mode=w, "
                 "tcpq://127.0.0.1:PORT")
      ->check(lcm_url())
      ->type_name("URL");
  app.add_option("--lcm-rate", o.rate_hz, "status messages per second at most")
      ->check(finite_in(1e-6, 1e9))
      ->type_name("HZ");
  app.add_option("--lcm-log", o.log,
                 "the same messages into an LCM log (as lcm-logger writes it), with --lcm or "
                 "alone")
      ->check(CLI::Validator(
          [](std::string& f) -> std::string {
            return f.empty() || f.find('?') != std::string::npos
                       ? "expected a file name, got '" + f + "'"
                       : "";
          },
          ""))
      ->type_name("FILE");
}

}  // namespace seatfe::cli
