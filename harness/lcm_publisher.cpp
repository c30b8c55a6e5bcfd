#include "lcm_publisher.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <lcm/lcm-cpp.hpp>
#include <stdexcept>

#include "frame_messages.hpp"
#include "seatfe_lcm/force_frame.hpp"
#include "seatfe_lcm/solver_status.hpp"

namespace seatfe::cli {

std::string check_lcm_url(const std::string& url) {
  auto starts = [&](const char* p) { return url.rfind(p, 0) == 0; };
  if (starts("memq://") || starts("file://")) return "";
  if (starts("tcpq://")) {
    const std::string host = url.substr(7, url.find_first_of(":/?", 7) - 7);
    if (host == "127.0.0.1" || host == "localhost") return "";
    return "tcpq:// must connect to 127.0.0.1 (loopback only), not '" + host + "'";
  }
  return "'" + url +
         "' is not a loopback transport (use memq://, file://PATH?mode=w or "
         "tcpq://127.0.0.1:PORT; seatfe never uses the multicast default)";
}

std::string reach_lcm_url(const std::string& url) {
  if (url.rfind("tcpq://", 0) != 0) return "";
  const std::size_t colon = url.find(':', 7);
  const std::size_t end = url.find_first_of("/?", 7);
  int port = 7700;  // LCM's tcpq default
  if (colon != std::string::npos && colon < end) {
    const std::string p = url.substr(colon + 1, end == std::string::npos ? end : end - colon - 1);
    long v = 0;
    const auto r = std::from_chars(p.data(), p.data() + p.size(), v);
    if (p.empty() || r.ec != std::errc() || r.ptr != p.data() + p.size() || v < 1 || v > 65535)
      return "'" + url + "': the port must be a number from 1 to 65535";
    port = static_cast<int>(v);
  }
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return std::string("cannot open a socket: ") + std::strerror(errno);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // the host: check_lcm_url allows loopback only
  const int rc = connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  const int err = errno;
  close(fd);
  if (rc == 0) return "";
  return "cannot reach " + url + " (" + std::strerror(err) + "; is `seatfe hub --port " +
         std::to_string(port) + "` running?)";
}

struct LcmPublisher::Impl {
  std::vector<std::unique_ptr<lcm::LCM>> out;  // the live URL and/or the log, each gets all
  long failed = 0;                             // messages LCM could not send (a hub gone)
  template <class M>
  void put(const char* channel, const M& m) {
    for (auto& l : out) failed += l->publish(channel, &m) != 0;
  }
};

LcmPublisher::LcmPublisher(const std::string& url, std::string configuration, std::string trial,
                           double rate_hz, double end_time, Contacts contacts,
                           const std::string& log_path)
    : config_(std::move(configuration)),
      trial_(std::move(trial)),
      min_interval_s_(rate_hz > 0.0 ? 1.0 / rate_hz : 0.0),
      end_time_(end_time),
      contacts_(std::move(contacts)) {
  impl_ = std::make_unique<Impl>();
  if (!url.empty()) {
    const std::string why = check_lcm_url(url);
    if (!why.empty()) throw std::runtime_error(why);
    const std::string unreachable = reach_lcm_url(url);
    if (!unreachable.empty()) throw std::runtime_error(unreachable);
    impl_->out.push_back(std::make_unique<lcm::LCM>(url));
    if (!impl_->out.back()->good()) throw std::runtime_error("LCM cannot open '" + url + "'");
  }
  if (!log_path.empty()) {  // an lcm-logger log of the same messages, written as they go
    impl_->out.push_back(std::make_unique<lcm::LCM>("file://" + log_path + "?mode=w"));
    if (!impl_->out.back()->good())
      throw std::runtime_error("cannot write the LCM log '" + log_path + "'");
  }
}

LcmPublisher::~LcmPublisher() = default;

void LcmPublisher::send_status(const solve::Progress& p, double progress) {
  seatfe_lcm::solver_status m;
  m.header.source = "simulation";
  m.header.configuration = config_;
  m.header.trial_id = trial_;
  m.header.sequence = status_seq_++;
  m.header.time = p.time;
  stamp(m.header);
  m.phase = p.phase;
  m.iteration = p.phase == "quasi-static" ? p.newton_iterations : p.cycle;
  m.residual = p.dr_ratio;
  m.kinetic_energy = p.energy.kinetic;
  m.internal_energy = p.energy.internal;
  m.external_work = p.energy.external_work;
  m.progress = progress;
  impl_->put("SEATFE_STATUS", m);
}

void LcmPublisher::start_stream(std::string configuration, std::string trial, double end_time) {
  streams_[{config_, trial_}] = {status_seq_, force_seq_, metrics_seq_, pressure_seq_};
  config_ = std::move(configuration);
  trial_ = std::move(trial);
  end_time_ = end_time;
  const auto it = streams_.find({config_, trial_});
  const std::array<long, 4> seq = it == streams_.end() ? std::array<long, 4>{} : it->second;
  status_seq_ = seq[0], force_seq_ = seq[1], metrics_seq_ = seq[2], pressure_seq_ = seq[3];
  newton_iterations_ = 0;
  last_ = {};
}

void LcmPublisher::progress(const solve::Progress& p) {
  newton_iterations_ = std::max(newton_iterations_, p.newton_iterations);
  const auto now = std::chrono::steady_clock::now();
  if (status_seq_ > 0 && std::chrono::duration<double>(now - last_).count() < min_interval_s_)
    return;
  last_ = now;
  const double end = p.end_time > 0.0 ? p.end_time : end_time_;
  send_status(p, end > 0.0 ? std::min(1.0, p.time / end) : 0.0);
}

void LcmPublisher::output(const solve::StateView& s) {
  if (seat_forces_) {
    measure::Frame fr;
    fr.configuration = config_;
    fr.trial_id = trial_;
    fr.time = s.time;
    const auto m = force_message(seat_forces_(), frame_header(fr, force_seq_++));
    impl_->put("SEATFE_FORCES_SIM", m);
    return;
  }
  if (!contacts_) return;
  const auto cs = contacts_();
  seatfe_lcm::force_frame f;
  f.header.source = "simulation";
  f.header.configuration = config_;
  f.header.trial_id = trial_;
  f.header.sequence = force_seq_++;
  f.header.time = s.time;
  stamp(f.header);
  f.n = static_cast<int32_t>(cs.size());
  f.sum_fx_n = f.sum_fz_n = 0.0;
  for (const auto& c : cs) {
    // the force the model exerts on the support: on the master side (the wall for walls)
    f.support.push_back((c.kind == "contact" ? "contact " : "rigid wall ") + std::to_string(c.id));
    f.fx_global_n.push_back(c.force_on_master.x());
    f.fz_global_n.push_back(c.force_on_master.z());
    f.fx_local_n.push_back(c.force_on_master.x());  // support frames come with the seat
    f.fz_local_n.push_back(c.force_on_master.z());
    f.tilt_deg.push_back(0.0);
    f.sum_fx_n += c.force_on_master.x();
    f.sum_fz_n += c.force_on_master.z();
  }
  f.body_weight_n = 0.0;
  impl_->put("SEATFE_FORCES_SIM", f);
}

void LcmPublisher::publish(const measure::Frame& frame) {
  FrameSequences seq{force_seq_, metrics_seq_, pressure_seq_};
  for (auto& l : impl_->out) {  // the same sequence numbers on each
    seq = {force_seq_, metrics_seq_, pressure_seq_};
    impl_->failed += publish_frame(*l, frame, seq);
  }
  force_seq_ = seq.forces;
  metrics_seq_ = seq.metrics;
  pressure_seq_ = seq.pressure;
}

long LcmPublisher::not_sent() const { return impl_->failed; }

void LcmPublisher::finish(const solve::Progress& last, bool ok) {
  solve::Progress p = last;  // the Newton iterations counted on the way, when not given
  p.newton_iterations = std::max(p.newton_iterations, newton_iterations_);
  send_status(p, ok ? 1.0 : (last.end_time > 0.0 ? last.time / last.end_time : 0.0));
}

}  // namespace seatfe::cli
