// seatfe replay: publishes the measured tables (data/experiments/) over LCM as experimental
// force frames (SEATFE_FORCES_EXP) and metrics frames (SEATFE_METRICS_EXP), one pair per
// configuration, in real time at a given rate or as fast as possible, optionally looped.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "lcm_publisher.hpp"
#include "seatfe/io/xsensor_reader.hpp"
#include "seatfe/measure/frame.hpp"
#include "seatfe/measure/support_frame.hpp"
#include "seatfe_lcm/force_frame.hpp"
#include "seatfe_lcm/metrics_frame.hpp"
#include "seatfe_lcm/pressure_frame.hpp"

namespace seatfe::cli {

namespace {

constexpr double kBodyWeightN = 80.0 * 9.81;  // the subject: 80 kg (physics.md anthropometry)

struct Table {
  std::vector<std::string> columns;
  std::vector<std::string> config;
  std::vector<std::vector<double>> rows;  // numeric columns after "config"
  double get(std::size_t r, const std::string& name, const std::string& file) const {
    for (std::size_t c = 1; c < columns.size(); ++c)
      if (columns[c] == name) return rows[r][c - 1];
    throw std::runtime_error(file + ": no column '" + name + "'");
  }
};

/// Reads a config-keyed CSV; errors name the file, the line and the column.
Table read_table(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open");
  Table t;
  std::string line;
  int ln = 0;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    return out;
  };
  while (std::getline(f, line)) {
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto cells = split(line);
    if (t.columns.empty()) {
      if (cells.empty() || cells[0] != "config")
        throw std::runtime_error(path + ":" + std::to_string(ln) +
                                 ": expected a header starting "
                                 "with 'config'");
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(ln) + ": " +
                               std::to_string(cells.size()) + " fields, expected " +
                               std::to_string(t.columns.size()));
    t.config.push_back(cells[0]);
    std::vector<double> v;
    for (std::size_t c = 1; c < cells.size(); ++c) {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(cells[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cells[c].size())
        throw std::runtime_error(path + ":" + std::to_string(ln) + ": column " + t.columns[c] +
                                 ": '" + cells[c] + "' is not a number");
      v.push_back(x);
    }
    t.rows.push_back(std::move(v));
  }
  if (t.rows.empty()) throw std::runtime_error(path + ": no data rows");
  return t;
}

void help() {
  std::printf(
      "usage: seatfe replay --lcm URL [options]\n\n"
      "Publishes the measured support forces (force_frame on SEATFE_FORCES_EXP, global and local\n"
      "frames, sums, body weight) and pressure metrics (metrics_frame on SEATFE_METRICS_EXP),\n"
      "one pair per configuration.\n\n"
      "options:\n"
      "  --lcm URL         loopback transport: memq://, file://LOG?mode=w, tcpq://127.0.0.1:PORT\n"
      "  --forces CSV      default data/experiments/experiment_forces.csv\n"
      "  --pressure CSV    default data/experiments/experiment_pressure.csv\n"
      "  --rate HZ         configurations per second (default 0: as fast as possible)\n"
      "  --loop N          publish the tables N times (default 1)\n"
      "  --trial ID        trial id in the messages (default: measured)\n\n"
      "recorded pressure maps (instead of the tables):\n"
      "  --map FILE        an XSENSOR export (text or PRO 7 CSV): every frame is published as a\n"
      "                    pressure_frame on SEATFE_PRESSURE_EXP with its metrics (CA, PP, MP,\n"
      "                    P_I..P_IV for the seat pan) on SEATFE_METRICS_EXP\n"
      "  --support SB|SP   which cushion the mat lay on (default SP)\n"
      "  --normal-force N  the load cells' normal force on that support: each map is corrected\n"
      "                    by f_corr = N / integrated pressure (Zemp et al. 2016), reported as\n"
      "                    fcorr_SB / fcorr_SP\n"
      "  --config NAME     configuration name of the map frames (default: recorded)\n");
}

}  // namespace

namespace {

/// Publishes the frames of an XSENSOR export, corrected by f_corr when the load cells' normal
/// force is given (docs/theory/measures.md, MS-5).
int replay_maps(const std::string& url, const std::string& path, const std::string& support,
                double normal_force, const std::string& config, const std::string& trial,
                double rate, int loops) {
  io::XsensorFile xs;
  try {
    xs = io::read_xsensor(path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe replay: input error: %s\n", e.what());
    return kInputError;
  }
  const double threshold =
      xs.threshold_kpa > 0.0 ? xs.threshold_kpa : measure::kDefaultThresholdKpa;
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "seatfe replay: LCM cannot open '%s'\n", url.c_str());
    return kOutputError;
  }
  long seq_p = 0, seq_m = 0;
  try {
    for (int loop = 0; loop < loops; ++loop)
      for (const auto& rec : xs.frames) {
        measure::PressureMap map = rec.map;
        double fcorr = 1.0;
        if (normal_force > 0.0) {
          fcorr = measure::correction_factor(map, normal_force, threshold);
          map = measure::corrected(map, normal_force, threshold);
        }
        const double t = rec.frame;  // the export's frame number stands for its time stamp
        seatfe_lcm::pressure_frame pf;
        pf.header = {"experiment", config, trial, seq_p++, t};
        pf.support = support;
        pf.rows = map.rows;
        pf.cols = map.cols;
        pf.pitch_mm = map.pitch;
        pf.threshold_kpa = threshold;
        pf.kpa.assign(map.kpa.begin(), map.kpa.end());
        pf.n = static_cast<int32_t>(pf.kpa.size());
        lcm.publish("SEATFE_PRESSURE_EXP", &pf);
        measure::Frame fr;
        measure::add_pressure_metrics(fr, support, measure::pressure_metrics(map, threshold));
        if (normal_force > 0.0) fr.set("fcorr_" + support, fcorr);
        seatfe_lcm::metrics_frame m;
        m.header = {"experiment", config, trial, seq_m++, t};
        for (const auto& [k, v] : fr.metrics) {
          m.name.push_back(k);
          m.value.push_back(v);
        }
        m.n = static_cast<int32_t>(m.name.size());
        lcm.publish("SEATFE_METRICS_EXP", &m);
        if (rate > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / rate));
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe replay: input error: %s: %s\n", path.c_str(), e.what());
    return kInputError;
  }
  std::printf("seatfe replay: published %ld pressure and %ld metrics frames from %s on %s\n", seq_p,
              seq_m, path.c_str(), url.c_str());
  return kOk;
}

}  // namespace

int replay_command(const std::vector<std::string>& args) {
  std::string url, forces = "data/experiments/experiment_forces.csv",
                   pressure = "data/experiments/experiment_pressure.csv", trial = "measured";
  double rate = 0.0;
  int loops = 1;
  std::string map_file, support = "SP", config = "recorded";
  double normal_force = 0.0;
  try {
    for (Args in(args); in.more();) {
      const std::string& a = in.take();
      if (a == "--help" || a == "-h") {
        help();
        return kOk;
      } else if (a == "--lcm") {
        url = in.value("a URL");
      } else if (a == "--forces") {
        forces = in.value("a CSV file");
      } else if (a == "--pressure") {
        pressure = in.value("a CSV file");
      } else if (a == "--rate") {
        rate = std::stod(in.value("a rate"));
      } else if (a == "--loop") {
        loops = std::stoi(in.value("a count"));
      } else if (a == "--trial") {
        trial = in.value("an id");
      } else if (a == "--map") {
        map_file = in.value("an XSENSOR export");
      } else if (a == "--support") {
        support = in.value("SB or SP");
        if (support != "SB" && support != "SP") throw std::invalid_argument("--support SB or SP");
      } else if (a == "--normal-force") {
        normal_force = std::stod(in.value("a force in N"));
        if (!(normal_force > 0.0)) throw std::invalid_argument("--normal-force must be > 0 N");
      } else if (a == "--config") {
        config = in.value("a name");
      } else {
        throw std::invalid_argument("unknown option " + a);
      }
    }
    if (url.empty()) throw std::invalid_argument("--lcm URL is required");
    const std::string why = check_lcm_url(url);
    if (!why.empty()) throw std::invalid_argument("--lcm: " + why);
    if (loops < 1 || rate < 0.0) throw std::invalid_argument("--loop >= 1 and --rate >= 0");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe replay: %s (seatfe replay --help)\n", e.what());
    return kUsage;
  }
  if (!map_file.empty())
    return replay_maps(url, map_file, support, normal_force, config, trial, rate, loops);
  Table F, P;
  try {
    F = read_table(forces);
    P = read_table(pressure);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe replay: input error: %s\n", e.what());
    return kInputError;
  }
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "seatfe replay: LCM cannot open '%s'\n", url.c_str());
    return kOutputError;
  }
  long seq_f = 0, seq_m = 0;
  try {
    for (int loop = 0; loop < loops; ++loop)
      for (std::size_t r = 0; r < F.rows.size(); ++r) {
        const std::string& cfg = F.config[r];
        seatfe_lcm::force_frame f;
        f.header = {"experiment", cfg, trial, seq_f++, 0.0};
        const double spa = F.get(r, "SPA_deg", forces), ba = F.get(r, "SP2BA_deg", forces);
        struct S {
          const char* name;
          double tilt;
        };
        for (const S& s : {S{"SB", measure::backrest_tilt(spa, ba)},
                           S{"SP", measure::seat_pan_tilt(spa)}, S{"FS", 0.0}}) {
          const std::string n = s.name;
          const double fx = F.get(r, "Fx_" + n + "_G", forces),
                       fz = F.get(r, "Fz_" + n + "_G", forces);
          // local columns as measured where the table has them, else from the tilt (MS-1)
          const auto l = measure::to_local({fx, fz}, s.tilt);
          const bool has_local = n != "FS";
          f.support.push_back(n);
          f.fx_global_n.push_back(fx);
          f.fz_global_n.push_back(fz);
          f.fx_local_n.push_back(has_local ? F.get(r, "Fx_" + n + "_L", forces) : l.fx);
          f.fz_local_n.push_back(has_local ? F.get(r, "Fz_" + n + "_L", forces) : l.fz);
          f.tilt_deg.push_back(s.tilt);
        }
        f.n = static_cast<int32_t>(f.support.size());
        f.sum_fx_n = F.get(r, "Sum_Fx", forces);
        f.sum_fz_n = F.get(r, "Sum_Fz", forces);
        f.body_weight_n = kBodyWeightN;
        lcm.publish("SEATFE_FORCES_EXP", &f);
        seatfe_lcm::metrics_frame m;
        m.header = {"experiment", cfg, trial, seq_m++, 0.0};
        std::size_t pr = 0;
        while (pr < P.config.size() && P.config[pr] != cfg) ++pr;
        if (pr == P.config.size())
          throw std::runtime_error(pressure + ": no row for configuration " + cfg);
        for (std::size_t c = 1; c < P.columns.size(); ++c) {
          m.name.push_back(P.columns[c]);
          m.value.push_back(P.rows[pr][c - 1]);
        }
        m.n = static_cast<int32_t>(m.name.size());
        lcm.publish("SEATFE_METRICS_EXP", &m);
        if (rate > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / rate));
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe replay: input error: %s\n", e.what());
    return kInputError;
  }
  std::printf("seatfe replay: published %ld force and %ld metrics frames on %s\n", seq_f, seq_m,
              url.c_str());
  return kOk;
}

}  // namespace seatfe::cli
