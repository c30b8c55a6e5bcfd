// seatfe compare: subscribes to simulated and experimental force and metrics frames, pairs them
// by configuration and prints and publishes D = Sim - Exp and D % = 100 D / |Exp| for every
// quantity both carry (comparison_result on SEATFE_COMPARISON). Malformed, duplicated,
// out-of-order and missing (by sequence number) messages are counted, never fatal.
#include <poll.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "frame_messages.hpp"
#include "lcm_publisher.hpp"
#include "message_check.hpp"
#include "options.hpp"
#include "seatfe_lcm/comparison_result.hpp"
#include "seatfe_lcm/force_frame.hpp"
#include "seatfe_lcm/metrics_frame.hpp"

namespace seatfe::cli {

namespace {

using Quantities = std::map<std::string, double>;

struct Counters {
  long received = 0, malformed = 0, duplicated = 0, out_of_order = 0, missing = 0;
};

/// D = Sim - Exp, D % = 100 D / |Exp| (the reference tables) for the quantities both have.
seatfe_lcm::comparison_result compare(const std::string& cfg, const Quantities& sim,
                                      const Quantities& exp, const std::string& sim_trial,
                                      const std::string& exp_trial, int64_t seq) {
  seatfe_lcm::comparison_result c;
  c.header = {"comparison", cfg, sim_trial + " vs " + exp_trial, seq, 0.0, "", 0, ""};
  stamp(c.header);
  c.simulation_trial = sim_trial;
  c.experiment_trial = exp_trial;
  for (const auto& [q, e] : exp) {
    auto it = sim.find(q);
    if (it == sim.end()) continue;
    c.quantity.push_back(q);
    c.experiment.push_back(e);
    c.simulation.push_back(it->second);
    c.d.push_back(it->second - e);
    c.d_pct.push_back(e != 0.0 ? 100.0 * (it->second - e) / std::abs(e) : 0.0);
  }
  c.n = static_cast<int32_t>(c.quantity.size());
  return c;
}

class Comparator {
 public:
  Comparator(lcm::LCM& lcm, bool quiet) : lcm_(lcm), quiet_(quiet) {}
  void on_message(const lcm::ReceiveBuffer* rb, const std::string& channel) {
    ++n_.received;
    const bool sim = channel.find("_SIM") != std::string::npos;
    const bool forces = channel.rfind("SEATFE_FORCES", 0) == 0;
    seatfe_lcm::frame_header h;
    Quantities q;
    if (forces) {
      seatfe_lcm::force_frame f;
      if (!decode_checked(f, rb->data, rb->data_size)) return bad();
      h = f.header;
      for (int k = 0; k < f.n; ++k) {  // names of experiment_forces.csv
        q["Fx_" + f.support[k] + "_G"] = f.fx_global_n[k];
        q["Fz_" + f.support[k] + "_G"] = f.fz_global_n[k];
        q["Fx_" + f.support[k] + "_L"] = f.fx_local_n[k];
        q["Fz_" + f.support[k] + "_L"] = f.fz_local_n[k];
      }
      q["Sum_Fx"] = f.sum_fx_n;
      q["Sum_Fz"] = f.sum_fz_n;
    } else {
      seatfe_lcm::metrics_frame m;
      if (!decode_checked(m, rb->data, rb->data_size)) return bad();
      h = m.header;
      for (int k = 0; k < m.n; ++k) q[m.name[k]] = m.value[k];
    }
    // sequence bookkeeping per channel, trial and run: a publisher started again is a new
    // stream, its frames new ones (not duplicates of the last run's)
    auto& last = last_seq_[channel + "/" + h.trial_id + "/" + h.run_id];
    if (last.has && h.sequence == last.seq) {
      ++n_.duplicated;
      return;
    }
    if (last.has && h.sequence < last.seq) {
      ++n_.out_of_order;
      return;
    }
    if (last.has && h.sequence > last.seq + 1) n_.missing += h.sequence - last.seq - 1;
    last = {true, h.sequence};
    auto& side = (sim ? sim_ : exp_)[h.configuration];
    for (const auto& [k, v] : q) side.q[k] = v;
    side.trial = h.trial_id;
    auto s = sim_.find(h.configuration), e = exp_.find(h.configuration);
    if (s == sim_.end() || e == exp_.end()) return;
    const auto c = compare(h.configuration, s->second.q, e->second.q, s->second.trial,
                           e->second.trial, seq_++);
    lcm_.publish("SEATFE_COMPARISON", &c);
    last_ = c;
    if (!quiet_) print(c);
  }
  const Counters& counters() const { return n_; }
  long comparisons() const { return seq_; }
  const seatfe_lcm::comparison_result& last() const { return last_; }

 private:
  void bad() { ++n_.malformed; }
  static void print(const seatfe_lcm::comparison_result& c) {
    std::printf("%s (%s):\n  %-14s %12s %12s %10s %8s\n", c.header.configuration.c_str(),
                c.header.trial_id.c_str(), "quantity", "Exp", "Sim", "D", "D %");
    for (int k = 0; k < c.n; ++k)
      std::printf("  %-14s %12.4g %12.4g %10.4g %7.1f%%\n", c.quantity[k].c_str(), c.experiment[k],
                  c.simulation[k], c.d[k], c.d_pct[k]);
  }
  struct Side {
    Quantities q;
    std::string trial;
  };
  struct Seq {
    bool has = false;
    int64_t seq = 0;
  };
  lcm::LCM& lcm_;
  bool quiet_;
  std::map<std::string, Side> sim_, exp_;
  std::map<std::string, Seq> last_seq_;
  Counters n_;
  int64_t seq_ = 0;
  seatfe_lcm::comparison_result last_;
};

}  // namespace

/// The signal that asked the comparator to stop (0: none); its summary is printed all the same.
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

namespace {

/// Handles messages until the log ends, `seconds` pass on a live URL or a stop signal comes;
/// false when the connection to the hub was lost.
bool handle_messages(lcm::LCM& in, bool from_log, double seconds) {
  const auto t0 = std::chrono::steady_clock::now();
  bool lost = false;
  while (g_stop_signal == 0) {
    int r = 0;
    if (from_log) {
      r = in.handle();
    } else {
      // waited on here with poll, not by lcm's handleTimeout: after the hub closes the
      // connection, tcpq's descriptor is -1 and lcm's select on it aborts the process
      const int fd = in.getFileno();
      if (fd < 0) {
        lost = true;
        break;
      }
      pollfd p{fd, POLLIN, 0};
      const int ready = poll(&p, 1, 100);
      if (ready > 0) r = in.handle();
      lost = r < 0 || in.getFileno() < 0;  // tcpq's read failed: the hub is gone
    }
    if (r < 0 || lost) break;  // end of the log, an error, or the hub gone
    if (!from_log &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > seconds)
      break;
  }
  return !lost;
}

}  // namespace

int compare_command(const std::vector<std::string>& args) {
  std::string url, out;
  double seconds = 10.0;
  bool quiet = false;
  const auto app = make_app(
      "seatfe compare",
      "Pairs SEATFE_FORCES_SIM / _EXP and SEATFE_METRICS_SIM / _EXP by configuration and prints "
      "and publishes D and D % (SEATFE_COMPARISON). A file:// input is read to its end, as fast "
      "as it can (?speed=1 in the URL: at the recorded pace); otherwise it listens for SECONDS. "
      "SIGINT or SIGTERM stops it with its summary.");
  app->add_option("--lcm", url, "the LCM URL to read (loopback only)")
      ->required()
      ->check(lcm_url())
      ->type_name("URL");
  app->add_option("--out", out, "where to publish the comparison (default: the input)")
      ->check(lcm_url())
      ->type_name("URL");
  app->add_option("--for", seconds, "how long to listen on a live URL, s")
      ->check(finite_in(0.0, 1e9))
      ->type_name("SECONDS");
  app->add_flag("--quiet", quiet, "no line per comparison, only the summary");
  if (const int code = parse(*app, args); code >= 0) return code;
  for (const std::string& u : {url, out.empty() ? url : out})
    if (const std::string why = reach_lcm_url(u); !why.empty()) {
      std::fprintf(stderr, "seatfe compare: %s\n", why.c_str());
      return kOutputError;
    }
  const bool from_log = url.rfind("file://", 0) == 0;
  std::string in_url = url;
  if (from_log && url.find("speed=") == std::string::npos) {
    // LCM's log reader keeps the recorded pace unless told otherwise: read as fast as possible
    in_url += (url.find('?') == std::string::npos ? "?speed=0" : "&speed=0");
    if (!quiet)
      std::printf(
          "seatfe compare: reading the log as fast as it can (add ?speed=1 to the URL "
          "for its recorded pace)\n");
  }
  lcm::LCM in(in_url);
  lcm::LCM pub(out.empty() ? url : out);
  if (!in.good() || !pub.good()) {
    std::fprintf(stderr, "seatfe compare: LCM cannot open '%s'\n", url.c_str());
    return kOutputError;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line at a time, also into a pipe or a file
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;  // no SA_RESTART: the wait returns at once
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  Comparator cmp(pub, quiet);
  for (const char* ch :
       {"SEATFE_FORCES_SIM", "SEATFE_FORCES_EXP", "SEATFE_METRICS_SIM", "SEATFE_METRICS_EXP"})
    in.subscribe(ch, &Comparator::on_message, &cmp);
  const bool lost = !handle_messages(in, from_log, seconds);
  if (lost) std::fprintf(stderr, "seatfe compare: lost the connection to %s\n", url.c_str());
  const Counters& n = cmp.counters();
  std::printf(
      "seatfe compare: %ld messages, %ld comparisons; malformed %ld, duplicated %ld, "
      "out of order %ld, missing %ld%s\n",
      n.received, cmp.comparisons(), n.malformed, n.duplicated, n.out_of_order, n.missing,
      g_stop_signal ? (g_stop_signal == SIGINT ? " (stopped by SIGINT)" : " (stopped by SIGTERM)")
                    : "");
  return lost ? kOutputError : kOk;
}

}  // namespace seatfe::cli
