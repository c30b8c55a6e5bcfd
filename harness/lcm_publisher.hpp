#pragma once
// Publishes a running solve over LCM: solver_status (rate-limited, and the last one) on
// SEATFE_STATUS and, at every output state, a force_frame of the contact interfaces and rigid
// walls (the force the model exerts on each) on SEATFE_FORCES_SIM. LCM stays in the harness.
#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/measure/frame.hpp"
#include "seatfe/solve/observer.hpp"

namespace seatfe::cli {

/// Loopback only: memq://, file://, or tcpq:// to 127.0.0.1 / localhost (never the multicast
/// default). Returns an empty string when the URL is acceptable, else why not.
std::string check_lcm_url(const std::string& url);

/// For tcpq:// URLs, whether a hub listens there (one TCP connection, closed at once): an
/// empty string when it does (or the URL is not tcpq://), else why not. LCM's own tcpq client
/// retries for ever and then aborts inside select(), so every command asks this first.
std::string reach_lcm_url(const std::string& url);

class LcmPublisher : public solve::Observer {
 public:
  using Contacts = std::function<std::vector<contact::InterfaceResult>()>;
  using SeatForcesFn = std::function<measure::SeatForces()>;
  /// Throws std::runtime_error when LCM cannot open the URL.
  /// `url` (may be empty) live, and `log_path` (may be empty) an LCM log of the same messages.
  LcmPublisher(const std::string& url, std::string configuration, std::string trial, double rate_hz,
               double end_time, Contacts contacts, const std::string& log_path = "");
  ~LcmPublisher() override;
  /// Publishes from now on as another stream (a sweep's case, or the sweep's own status): its
  /// configuration, trial and end time; each stream keeps its own sequence numbers, from 0.
  void start_stream(std::string configuration, std::string trial, double end_time);
  void progress(const solve::Progress& p) override;
  void output(const solve::StateView& s) override;
  /// Output states publish the supports' forces (SB, SP, FS) instead of per interface.
  void set_seat_forces(SeatForcesFn f) { seat_forces_ = std::move(f); }
  /// Publishes the last status (progress 1 when ok).
  void finish(const solve::Progress& last, bool ok);
  /// Publishes a measured frame: forces, metrics and maps (frame_messages.hpp).
  void publish(const measure::Frame& frame);
  long status_sent() const { return status_seq_; }
  long forces_sent() const { return force_seq_; }
  long metrics_sent() const { return metrics_seq_; }
  long maps_sent() const { return pressure_seq_; }
  /// Messages LCM could not send (their counts above include them): the hub went away.
  long not_sent() const;

 private:
  long newton_iterations_ = 0;  // the most seen in progress reports
  // the sequence numbers (status, force, metrics, maps) of the streams not current
  std::map<std::pair<std::string, std::string>, std::array<long, 4>> streams_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string config_, trial_;
  double min_interval_s_, end_time_;
  Contacts contacts_;
  SeatForcesFn seat_forces_;
  long status_seq_ = 0, force_seq_ = 0, metrics_seq_ = 0, pressure_seq_ = 0;
  std::chrono::steady_clock::time_point last_{};
  void send_status(const solve::Progress& p, double progress);
};

/// Forwards to several observers (the VTU sink and the publisher).
class TeeObserver : public solve::Observer {
 public:
  explicit TeeObserver(std::vector<solve::Observer*> to) : to_(std::move(to)) {}
  void progress(const solve::Progress& p) override {
    for (auto* o : to_) o->progress(p);
  }
  void output(const solve::StateView& s) override {
    for (auto* o : to_) o->output(s);
  }
  bool stop_requested() override {
    for (auto* o : to_)
      if (o->stop_requested()) return true;
    return false;
  }
  solve::LogLevel log_level() const override {
    solve::LogLevel l = solve::LogLevel::Quiet;
    for (auto* o : to_)
      if (static_cast<int>(o->log_level()) > static_cast<int>(l)) l = o->log_level();
    return l;
  }
  void log(solve::LogLevel level, const std::string& line) override {
    for (auto* o : to_)
      if (static_cast<int>(level) <= static_cast<int>(o->log_level())) o->log(level, line);
  }

 private:
  std::vector<solve::Observer*> to_;
};

}  // namespace seatfe::cli
