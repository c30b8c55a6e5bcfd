#pragma once
// One seating configuration end to end (docs/theory/study.md, ST-1..4): the body built in the
// seat's posture, the seat fitted to it, gravity, the settling run's controls, and the Frame of
// everything the experiment measures at the solver's final state.
#include <string>
#include <vector>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/generate/body.hpp"
#include "seatfe/generate/seat.hpp"
#include "seatfe/measure/frame.hpp"
#include "seatfe/measure/tissue_roi.hpp"

namespace seatfe::study {

/// The subject's choice of the foot support's height (study.md ST-10; the study reports none).
enum class FootSupportRule {
  Raise,           ///< a fixed raise above the unloaded soles
  LowerLegWeight,  ///< moved until the feet carry the lower legs' weight
  LowerLegMoment   ///< moved until the feet carry what balances the lower legs about the knees
};

struct SeatingCase {
  std::string name = "custom";  ///< the configuration (compared with a measurement of that name)
  generate::SeatSpec seat;      ///< angles, cushions (foam loaded), foot support angle, friction
  bool pan_length_from_body = true;    ///< front edge 40 mm behind the knee hollow
  bool foot_support_from_body = true;  ///< under the soles at the release gap
  /// how the foot support's height is set in the settle (study.md ST-10)
  FootSupportRule foot_support_rule = FootSupportRule::Raise;
  /// mm: the raise along the support's normal over the first 0.2 s (FootSupportRule::Raise;
  /// the calibration's foot_support.raise_mm)
  double foot_support_raise_mm = 0.0;
  generate::BodySpec body;
  double gravity = 9810.0;     ///< mm/s^2
  double settle_time_s = 1.0;  ///< explicit: simulated settling time
  double damping = 0.0;        ///< explicit: mass damping, 1/s (0: ST-2's choice)
  double dt2ms = -2.0e-4;      ///< explicit: selective mass scaling below this step (EX-12)
};

struct SeatingModel {
  std::string name;
  Model model;
  generate::Seat seat;
  generate::Body body;
  std::vector<measure::SupportLink> links;
  /// the foot support's displacement curve that the relaxed-knee rule drives (0: none; ST-10)
  Id foot_rule_curve = 0;
  FootSupportRule foot_rule = FootSupportRule::Raise;
  std::size_t body_node_count = 0;  ///< the body's nodes come first, the seat's after them
  double weight_n = 0.0;            ///< the body's weight, N
  double build_seconds = 0.0;
};

/// Applies the tuned parameters of a calibration file (data/calibration/seatfe_calibration.toml,
/// ST-4) to the case: flesh and joints of its body, the foot support's raise. Throws InputError
/// naming the file, line and key.
void apply_calibration(const std::string& path, SeatingCase& c);

/// Builds body, seat, contacts, gravity and controls (ST-1, ST-2). Throws InputError for
/// impossible parameters (naming them).
SeatingModel build_seating_model(const SeatingCase& c);

/// Tissue under both ITs in both ROIs (20 and 50 mm): before loading at the reference
/// coordinates, loaded at X + u with the cylinders under the moved ITs (MS-7, MS-8).
struct TissueResult {
  double diameter_mm = 20.0;
  std::vector<measure::TissueChange> sides;  ///< left, right
};
std::vector<TissueResult> measure_tissue_under_its(const SeatingModel& s,
                                                   const std::vector<double>& u);

/// The simulated Frame: forces and both maps with their metrics from the contact's last
/// evaluation, and the tissue measures (ST-3).
measure::Frame seating_frame(const SeatingModel& s, const contact::ContactSystem& contact,
                             const std::vector<TissueResult>& tissue);

}  // namespace seatfe::study
