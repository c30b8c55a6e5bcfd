#pragma once
// A measure::Frame as LCM messages (lcmtypes/README.md): its forces as a force_frame, its
// scalars as a metrics_frame, each pressure map as a pressure_frame, on the channels
// SEATFE_FORCES_SIM / _EXP, SEATFE_METRICS_SIM / _EXP and SEATFE_PRESSURE_SIM / _EXP by the
// frame's source. Every publisher of frames (run, replay) goes through here.
#include <lcm/lcm-cpp.hpp>
#include <string>

#include "seatfe/measure/frame.hpp"
#include "seatfe_lcm/force_frame.hpp"
#include "seatfe_lcm/metrics_frame.hpp"
#include "seatfe_lcm/pressure_frame.hpp"

namespace seatfe::cli {

/// "_SIM" or "_EXP".
std::string channel_suffix(measure::Source source);

/// The header of frame f's messages, stamped (run id, wall clock, publisher).
seatfe_lcm::frame_header frame_header(const measure::Frame& f, int64_t sequence);

/// This process's run id: host, process id and start time; the same for all its messages.
const std::string& run_id();
/// The publisher field's command word (run, solve, replay, compare), set once at start.
void set_publisher(const std::string& command);
/// Fills a header's run id, wall-clock time and publisher.
void stamp(seatfe_lcm::frame_header& h);

/// SB, SP, FS with global and local components, tilts, sums and body weight (MS-1, MS-6).
seatfe_lcm::force_frame force_message(const measure::SeatForces& forces,
                                      const seatfe_lcm::frame_header& header);

seatfe_lcm::metrics_frame metrics_message(const measure::Frame& f,
                                          const seatfe_lcm::frame_header& header);

seatfe_lcm::pressure_frame pressure_message(const std::string& support,
                                            const measure::PressureMap& map, double threshold_kpa,
                                            const seatfe_lcm::frame_header& header);

/// Sequence numbers per channel kind, kept by one publisher across frames.
struct FrameSequences {
  long forces = 0, metrics = 0, pressure = 0;
};

/// Publishes all of a frame (forces if it has them, metrics if any, every map); returns how
/// many of its messages LCM could not send.
int publish_frame(lcm::LCM& lcm, const measure::Frame& f, FrameSequences& seq);

}  // namespace seatfe::cli
