#pragma once
// One measured Frame of a seat at the solver's current state: the support forces, each
// cushion's pressure map and its metrics (docs/theory/measures.md, MS-2..6).
#include <string>
#include <vector>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/generate/seat.hpp"
#include "seatfe/measure/frame.hpp"

namespace seatfe::study {

struct SeatFrameInput {
  const generate::Seat* seat = nullptr;
  const std::vector<measure::SupportLink>* links = nullptr;
  const contact::ContactSystem* contact = nullptr;  ///< after the solver's last evaluation
  const std::vector<Vec3>* coords = nullptr;        ///< the model's reference coordinates
  double body_weight_n = 0.0;
  std::string configuration, trial_id;
  double time = 0.0;
  double threshold_kpa = measure::kDefaultThresholdKpa;
};

/// The frame of a simulation (source: simulation; simulated maps need no f_corr). Throws
/// std::invalid_argument when an input is missing or a link names an unknown interface.
measure::Frame seat_frame(const SeatFrameInput& in);

}  // namespace seatfe::study
