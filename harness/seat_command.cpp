// seatfe seat: builds the reconfigurable seat from parameters and writes it as an LS-DYNA
// keyword deck (docs/theory/seat.md), for other solvers or to inspect in a pre-processor.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "data_dir.hpp"
#include "exit_codes.hpp"
#include "seatfe/core/error.hpp"
#include "seatfe/generate/seat.hpp"
#include "seatfe/io/foam_curve_file.hpp"
#include "seatfe/io/keyword_writer.hpp"

namespace seatfe::cli {

namespace {

void help() {
  std::printf(
      "usage: seatfe seat --out DECK [options]\n\n"
      "Builds the experiment's reconfigurable seat (seat pan and backrest foam cushions on fixed\n"
      "plates, a rigid foot support) and writes it as an LS-DYNA keyword deck. Prints each\n"
      "support's local frame and pressure-mat placement.\n\n"
      "options:\n"
      "  --out DECK        the deck to write (required)\n"
      "  --spa DEG         seat pan angle, front edge raised (default 0)\n"
      "  --sp2ba DEG       seat pan to backrest angle (default 100)\n"
      "  --foam CSV        foam curve (default data/foam/seat_foam_estimated.csv)\n"
      "  --pan-length MM   seat pan cushion length (default 609.6)\n"
      "  --foot X,Z,DEG    foot support centre forward of and above the seat reference point,\n"
      "                    and its angle (default 800,-450,0)\n");
}

std::vector<double> numbers(const std::string& s, std::size_t n, const std::string& opt) {
  std::vector<double> v;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t c = s.find(',', pos);
    v.push_back(
        whole_number(s.substr(pos, c == std::string::npos ? std::string::npos : c - pos), opt));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  if (v.size() != n) throw std::invalid_argument(opt + " needs " + std::to_string(n) + " numbers");
  return v;
}

}  // namespace

int seat_command(const std::vector<std::string>& args) {
  std::string out, foam = default_data_dir() + "/foam/seat_foam_estimated.csv";
  generate::SeatSpec spec;
  try {
    for (Args in(args); in.more();) {
      const std::string& a = in.take();
      if (a == "--help" || a == "-h") {
        help();
        return kOk;
      } else if (a == "--out") {
        out = in.value("a file");
      } else if (a == "--spa") {
        spec.spa_deg = in.number("an angle");
      } else if (a == "--sp2ba") {
        spec.sp2ba_deg = in.number("an angle");
      } else if (a == "--foam") {
        foam = in.value("a CSV file");
      } else if (a == "--pan-length") {
        spec.seat_pan->length = in.number("a length");
      } else if (a == "--foot") {
        const auto v = numbers(in.value("X,Z,DEG"), 3, a);
        spec.foot_support->x = v[0];
        spec.foot_support->z = v[1];
        spec.foot_support->angle_deg = v[2];
      } else {
        throw std::invalid_argument("unknown option " + a);
      }
    }
    if (out.empty()) throw std::invalid_argument("--out DECK is required");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seatfe seat: %s (seatfe seat --help)\n", e.what());
    return kUsage;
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
