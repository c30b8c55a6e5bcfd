// seatfe replay: publishes the measured tables (data/experiments/) over LCM as experimental
// force frames (SEATFE_FORCES_EXP) and metrics frames (SEATFE_METRICS_EXP), one pair per
// configuration, in real time at a given rate or as fast as possible, optionally looped.
#include <chrono>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "data_dir.hpp"
#include "exit_codes.hpp"
#include "frame_messages.hpp"
#include "lcm_publisher.hpp"
#include "options.hpp"
#include "seatfe/io/experiment_tables.hpp"
#include "seatfe/io/xsensor_reader.hpp"
#include "seatfe/measure/frame.hpp"

namespace seatfe::cli {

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
        measure::Frame fr;
        fr.source = measure::Source::Experiment;
        fr.configuration = config;
        fr.trial_id = trial;
        fr.time = t;
        measure::add_pressure_metrics(fr, support, measure::pressure_metrics(map, threshold));
        if (normal_force > 0.0) fr.set("fcorr_" + support, fcorr);
        const auto pf = pressure_message(support, map, threshold, frame_header(fr, seq_p++));
        const auto m = metrics_message(fr, frame_header(fr, seq_m++));
        if (lcm.publish("SEATFE_PRESSURE_EXP", &pf) != 0 ||
            lcm.publish("SEATFE_METRICS_EXP", &m) != 0) {
          std::fprintf(stderr, "seatfe replay: publishing on %s failed (the hub went away?)\n",
                       url.c_str());
          return kOutputError;
        }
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

/// Publishes every event of an LCM log again, at the log's pace times `speed` (0: at once).
int replay_log(const std::string& url, const std::string& path, double speed, int loops) {
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "seatfe replay: LCM cannot open '%s'\n", url.c_str());
    return kOutputError;
  }
  long events = 0;
  for (int loop = 0; loop < loops; ++loop) {
    lcm::LogFile log(path, "r");
    if (!log.good()) {
      std::fprintf(stderr, "seatfe replay: input error: %s: cannot open as an LCM log\n",
                   path.c_str());
      return kInputError;
    }
    const auto wall0 = std::chrono::steady_clock::now();
    int64_t t0 = -1;
    while (const lcm::LogEvent* ev = log.readNextEvent()) {
      if (t0 < 0) t0 = ev->timestamp;
      if (speed > 0.0) {  // the event's time in the log, scaled (microseconds)
        const auto due = wall0 + std::chrono::microseconds(static_cast<int64_t>(
                                     static_cast<double>(ev->timestamp - t0) / speed));
        std::this_thread::sleep_until(due);
      }
      if (lcm.publish(ev->channel, ev->data, static_cast<unsigned>(ev->datalen)) != 0) {
        std::fprintf(stderr, "seatfe replay: publishing on %s failed (is the hub running?)\n",
                     url.c_str());
        return kOutputError;
      }
      ++events;
    }
  }
  std::printf("seatfe replay: published %ld events of %s on %s\n", events, path.c_str(),
              url.c_str());
  return kOk;
}

/// The command line of `seatfe replay`.
struct ReplayArgs {
  std::string url, forces, pressure, trial = "measured";
  double rate = 0.0, speed = 0.0, normal_force = 0.0;
  int loops = 1;
  std::string map_file, log_file, support = "SP", config = "recorded";
};

/// The command line into `a`; -1 to go on, else the exit code (parse()).
int parse_replay_args(const std::vector<std::string>& args, ReplayArgs& a) {
  const std::string data = default_data_dir();
  a.forces = data + "/experiments/experiment_forces.csv";
  a.pressure = data + "/experiments/experiment_pressure.csv";
  const auto app = make_app("seatfe replay",
                            "Publishes the measured support forces (force_frame on "
                            "SEATFE_FORCES_EXP, global and local frames, sums, body weight) and "
                            "pressure metrics (metrics_frame on SEATFE_METRICS_EXP), one pair per "
                            "configuration; or recorded pressure maps; or a recorded LCM log.");
  app->add_option("--lcm", a.url,
                  "loopback transport: memq://, file://LOG?mode=w, tcpq://127.0.0.1:PORT")
      ->required()
      ->check(lcm_url())
      ->type_name("URL");
  app->add_option("--forces", a.forces, "the measured forces")->type_name("CSV");
  app->add_option("--pressure", a.pressure, "the measured pressure metrics")->type_name("CSV");
  app->add_option("--rate", a.rate, "configurations per second (0: as fast as possible)")
      ->check(finite_in(0.0, 1e9))
      ->type_name("HZ");
  app->add_option("--loop", a.loops, "publish the tables N times")
      ->check(whole_in(1, 1000000))
      ->type_name("N");
  app->add_option("--trial", a.trial, "trial id in the messages")->type_name("ID");
  const std::string maps = "recorded pressure maps (instead of the tables)";
  app->add_option("--map", a.map_file,
                  "an XSENSOR export (text or PRO 7 CSV): every frame is published as a "
                  "pressure_frame on SEATFE_PRESSURE_EXP with its metrics (CA, PP, MP, P_I..P_IV "
                  "for the seat pan) on SEATFE_METRICS_EXP")
      ->group(maps)
      ->type_name("FILE");
  app->add_option("--support", a.support, "which cushion the mat lay on")
      ->check(one_of("SB", "SP"))
      ->group(maps)
      ->type_name("SB|SP");
  app->add_option("--normal-force", a.normal_force,
                  "the load cells' normal force on that support: each map is corrected by f_corr "
                  "= N / integrated pressure (Zemp et al. 2016), reported as fcorr_SB / fcorr_SP")
      ->check(finite_in(1e-9, 1e9))
      ->group(maps)
      ->type_name("N")
      ->default_str("");
  app->add_option("--config", a.config, "configuration name of the map frames")
      ->group(maps)
      ->type_name("NAME");
  const std::string logs =
      "a recorded LCM log (a simulation's --lcm file://LOG?mode=w, or "
      "lcm-logger's)";
  app->add_option("--log", a.log_file, "every event of the log is published again on its channel")
      ->group(logs)
      ->type_name("FILE");
  app->add_option("--speed", a.speed,
                  "1: the log's own timing, 2: twice as fast, 0: as fast as possible")
      ->check(finite_in(0.0, 1e9))
      ->group(logs)
      ->type_name("X");
  return parse(*app, args);
}

/// The measured tables published as force and metrics frames, `loops` times at `rate`.
int replay_tables(const ReplayArgs& a) {
  std::vector<measure::Frame> frames;
  try {
    frames = io::read_experiment_frames(a.forces, a.pressure);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe replay: input error: %s\n", e.what());
    return kInputError;
  }
  lcm::LCM lcm(a.url);
  if (!lcm.good()) {
    std::fprintf(stderr, "seatfe replay: LCM cannot open '%s'\n", a.url.c_str());
    return kOutputError;
  }
  FrameSequences seq;
  for (int loop = 0; loop < a.loops; ++loop)
    for (measure::Frame f : frames) {
      f.trial_id = a.trial;
      if (publish_frame(lcm, f, seq) > 0) {
        std::fprintf(stderr, "seatfe replay: publishing on %s failed (the hub went away?)\n",
                     a.url.c_str());
        return kOutputError;
      }
      if (a.rate > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / a.rate));
    }
  std::printf("seatfe replay: published %ld force and %ld metrics frames on %s\n", seq.forces,
              seq.metrics, a.url.c_str());
  return kOk;
}

}  // namespace

int replay_command(const std::vector<std::string>& args) {
  ReplayArgs a;
  if (const int code = parse_replay_args(args, a); code >= 0) return code;
  if (const std::string why = reach_lcm_url(a.url); !why.empty()) {  // nothing would be sent
    std::fprintf(stderr, "seatfe replay: %s\n", why.c_str());
    return kOutputError;
  }
  if (!a.log_file.empty()) return replay_log(a.url, a.log_file, a.speed, a.loops);
  if (!a.map_file.empty())
    return replay_maps(a.url, a.map_file, a.support, a.normal_force, a.config, a.trial, a.rate,
                       a.loops);
  return replay_tables(a);
}

}  // namespace seatfe::cli
