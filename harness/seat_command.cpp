// seatfe seat: builds the reconfigurable seat from parameters and writes it as an LS-DYNA
// keyword deck (docs/theory/seat.md), for other solvers or to inspect in a pre-processor.
#include <cstdio>
#include <string>
#include <vector>

#include "commands.hpp"
#include "data_dir.hpp"
#include "exit_codes.hpp"
#include "options.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/generate/seat.hpp"
#include "seatfe/io/foam_curve_file.hpp"
#include "seatfe/io/keyword_writer.hpp"

namespace seatfe::cli {

int seat_command(const std::vector<std::string>& args) {
  std::string out, foam = default_data_dir() + "/foam/seat_foam_estimated.csv";
  generate::SeatSpec spec;
  std::vector<double> foot;
  const auto app = make_app("seatfe seat",
                            "Builds the experiment's reconfigurable seat (seat pan and backrest "
                            "foam cushions on fixed plates, a rigid foot support) and writes it "
                            "as an LS-DYNA keyword deck. Prints each support's local frame and "
                            "pressure-mat placement.");
  app->add_option("--out", out, "the deck to write")->required()->type_name("DECK");
  app->add_option("--spa", spec.spa_deg, "seat pan angle, front edge raised, deg")
      ->check(finite())
      ->type_name("DEG");
  app->add_option("--sp2ba", spec.sp2ba_deg, "seat pan to backrest angle, deg")
      ->check(finite())
      ->type_name("DEG");
  app->add_option("--foam", foam, "the foam curve")->type_name("CSV");
  app->add_option("--pan-length", spec.seat_pan->length, "seat pan cushion length, mm")
      ->check(finite())
      ->type_name("MM");
  app->add_option("--foot", foot,
                  "foot support centre forward of and above the seat reference point, mm, and "
                  "its angle, deg (default 800,-450,0)")
      ->delimiter(',')
      ->expected(3)
      ->check(finite())
      ->type_name("X,Z,DEG");
  if (const int code = parse(*app, args); code >= 0) return code;
  if (!foot.empty()) {
    spec.foot_support->x = foot[0];
    spec.foot_support->z = foot[1];
    spec.foot_support->angle_deg = foot[2];
  }

  Model m;
  generate::Seat seat;
  try {
    const auto curve = io::read_foam_curve(foam);
    spec.seat_pan->foam.curve = curve.curve;
    spec.backrest->foam.curve = curve.curve;
    spec.backrest->foam.shape = 5.0;  // docs/reference/experiment.md: backrest SHAPE 5
    m = generate::build_seat_model(spec, &seat);
    std::printf("seatfe seat: foam %s (%s)\n", foam.c_str(), curve.status.c_str());
  } catch (const InputError& e) {
    std::fprintf(stderr, "seatfe seat: input error: %s\n", e.what());
    return kInputError;
  }
  for (const auto& c : seat.cushions)
    std::printf(
        "  %s: part %lld, tilt %.2f deg, normal (%.4f, %.4f, %.4f), mat origin "
        "(%.2f, %.2f, %.2f) mm\n",
        measure::support_code(c.support), static_cast<long long>(c.part_id), c.tilt_deg,
        c.normal.x(), c.normal.y(), c.normal.z(), c.mat.origin.x(), c.mat.origin.y(),
        c.mat.origin.z());
  if (seat.foot_wall)
    std::printf("  FS: rigid wall %lld, tilt %.2f deg\n", static_cast<long long>(*seat.foot_wall),
                seat.foot_tilt_deg);
  try {
    io::write_keyword_file(m, out);
  } catch (const InputError& e) {
    std::fprintf(stderr, "seatfe seat: output error: %s\n", e.what());
    return kOutputError;
  }
  std::printf("  %zu nodes, %zu elements written to %s\n", m.num_nodes(), m.num_elements(),
              out.c_str());
  return kOk;
}

}  // namespace seatfe::cli
