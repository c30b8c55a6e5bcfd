#include "frame_messages.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "seatfe/core/version.hpp"

namespace seatfe::cli {

namespace {
std::string& publisher_name() {
  static std::string name = std::string("seatfe ") + seatfe::version();
  return name;
}
std::int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

void set_publisher(const std::string& command) {
  publisher_name() = std::string("seatfe ") + seatfe::version() + " " + command;
}

const std::string& run_id() {
  // the host, the process and its start: unique per publishing process
  static const std::string id = [] {
    char host[64] = {};
    if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
    char b[160];
    std::snprintf(b, sizeof b, "%s-%ld-%lld", host, static_cast<long>(getpid()),
                  static_cast<long long>(now_us()));
    return std::string(b);
  }();
  return id;
}

void stamp(seatfe_lcm::frame_header& h) {
  h.run_id = run_id();
  h.wall_time_us = now_us();
  h.publisher = publisher_name();
}

std::string channel_suffix(measure::Source source) {
  return source == measure::Source::Simulation ? "_SIM" : "_EXP";
}

seatfe_lcm::frame_header frame_header(const measure::Frame& f, int64_t sequence) {
  seatfe_lcm::frame_header h;
  h.source = measure::source_name(f.source);
  h.configuration = f.configuration;
  h.trial_id = f.trial_id;
  h.sequence = sequence;
  h.time = f.time;
  stamp(h);
  return h;
}

seatfe_lcm::force_frame force_message(const measure::SeatForces& forces,
                                      const seatfe_lcm::frame_header& header) {
  seatfe_lcm::force_frame m;
  m.header = header;
  for (const measure::Support s :
       {measure::Support::SeatBack, measure::Support::SeatPan, measure::Support::FootSupport}) {
    const measure::SupportForce& f = forces[s];
    m.support.push_back(measure::support_code(s));
    m.fx_global_n.push_back(f.g.fx);
    m.fz_global_n.push_back(f.g.fz);
    m.fx_local_n.push_back(f.l.fx);
    m.fz_local_n.push_back(f.l.fz);
    m.tilt_deg.push_back(f.tilt_deg);
  }
  m.n = static_cast<int32_t>(m.support.size());
  m.sum_fx_n = forces.sum_fx;
  m.sum_fz_n = forces.sum_fz;
  m.body_weight_n = forces.body_weight_n;
  return m;
}

seatfe_lcm::metrics_frame metrics_message(const measure::Frame& f,
                                          const seatfe_lcm::frame_header& header) {
  seatfe_lcm::metrics_frame m;
  m.header = header;
  for (const auto& [k, v] : f.metrics) {
    m.name.push_back(k);
    m.value.push_back(v);
  }
  m.n = static_cast<int32_t>(m.name.size());
  return m;
}

seatfe_lcm::pressure_frame pressure_message(const std::string& support,
                                            const measure::PressureMap& map, double threshold_kpa,
                                            const seatfe_lcm::frame_header& header) {
  seatfe_lcm::pressure_frame m;
  m.header = header;
  m.support = support;
  m.rows = map.rows;
  m.cols = map.cols;
  m.pitch_mm = map.pitch;
  m.threshold_kpa = threshold_kpa;
  m.kpa.assign(map.kpa.begin(), map.kpa.end());
  m.n = static_cast<int32_t>(m.kpa.size());
  return m;
}

int publish_frame(lcm::LCM& lcm, const measure::Frame& f, FrameSequences& seq) {
  const std::string sfx = channel_suffix(f.source);
  int failed = 0;  // lcm's publish returns non-zero where the message was not sent
  if (f.forces) {
    const auto m = force_message(*f.forces, frame_header(f, seq.forces++));
    failed += lcm.publish("SEATFE_FORCES" + sfx, &m) != 0;
  }
  if (!f.metrics.empty()) {
    const auto m = metrics_message(f, frame_header(f, seq.metrics++));
    failed += lcm.publish("SEATFE_METRICS" + sfx, &m) != 0;
  }
  for (const auto& [code, map] : f.maps) {
    const auto m = pressure_message(code, map, f.threshold_kpa, frame_header(f, seq.pressure++));
    failed += lcm.publish("SEATFE_PRESSURE" + sfx, &m) != 0;
  }
  return failed;
}

}  // namespace seatfe::cli
