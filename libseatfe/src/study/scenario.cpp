// Scenario files (docs/user-guide.md "Scenario files").
#include "seatfe/study/scenario.hpp"

#include <filesystem>

#include "seatfe/core/error.hpp"
#include "seatfe/generate/anthropometry.hpp"
#include "seatfe/io/foam_curve_file.hpp"
#include "seatfe/io/toml_reader.hpp"

namespace seatfe::study {

Scenario read_scenario(const std::string& path) {
  const io::TomlDocument d = io::read_toml_file(path);
  const std::string dim_prefix = "subject.dimensions.";
  std::vector<std::string> known{"name",
                                 "seat.spa_deg",
                                 "seat.sp2ba_deg",
                                 "seat.foam",
                                 "seat.pan_length_mm",
                                 "seat.pan_friction",
                                 "seat.back_friction",
                                 "seat.foot_support.x_mm",
                                 "seat.foot_support.z_mm",
                                 "seat.foot_support.angle_deg",
                                 "seat.foot_support.friction",
                                 "subject.stature_m",
                                 "subject.mass_kg",
                                 "solver.method",
                                 "output.dir"};
  for (const generate::Dimension& dim : generate::body_dimensions())
    known.push_back(dim_prefix + dim.name + "_mm");
  d.only(known);
  Scenario s;
  s.path = path;
  s.name = d.string("name", std::filesystem::path(path).stem().string());
  s.seat.spa_deg = d.number("seat.spa_deg");
  s.seat.sp2ba_deg = d.number("seat.sp2ba_deg", 100.0);
  s.seat.seat_pan->length = d.number("seat.pan_length_mm", 609.6);
  s.seat.seat_pan->friction = d.number("seat.pan_friction", 0.1);
  s.seat.backrest->friction = d.number("seat.back_friction", 0.1);
  auto& fs = *s.seat.foot_support;
  // without a position the foot support goes under the body's soles (the subject chose it)
  s.foot_support_from_body = !d.has("seat.foot_support.x_mm") && !d.has("seat.foot_support.z_mm");
  s.pan_length_from_body = !d.has("seat.pan_length_mm");
  fs.x = d.number("seat.foot_support.x_mm", fs.x);
  fs.z = d.number("seat.foot_support.z_mm", fs.z);
  fs.angle_deg = d.number("seat.foot_support.angle_deg", fs.angle_deg);
  fs.friction = d.number("seat.foot_support.friction", fs.friction);
  s.stature_m = d.number("subject.stature_m", 1.74);
  s.mass_kg = d.number("subject.mass_kg", 80.0);
  try {  // the body builder's range, named after the scenario's line (BD-2)
    generate::scaled_anthropometry(s.stature_m, s.mass_kg);
  } catch (const InputError& e) {
    const bool mass = std::string(e.what()).find("mass:") != std::string::npos;
    const char* key = mass || !d.has("subject.stature_m") ? "subject.mass_kg" : "subject.stature_m";
    throw InputError(d.where(key), std::string(e.what()).substr(6));  // without "body: "
  }
  for (const auto& [key, value] : d.values)  // measured dimensions (BD-2)
    if (key.rfind(dim_prefix, 0) == 0) {
      const std::string name = key.substr(dim_prefix.size(), key.size() - dim_prefix.size() - 3);
      const double mm = d.number(key);
      generate::Anthropometry probe;
      try {
        generate::set_dimension(probe, name, mm);
      } catch (const InputError& e) {
        throw InputError(path + ":" + std::to_string(value.line), key + ": " + e.what());
      }
      s.dimensions.emplace_back(name, mm);
    }
  s.method = d.string("solver.method", "quasi-static");
  if (s.method != "quasi-static" && s.method != "explicit" && s.method != "implicit-only")
    throw InputError(d.where("solver.method"),
                     "solver.method: expected \"quasi-static\", \"explicit\" or "
                     "\"implicit-only\", found \"" +
                         s.method + "\"");
  s.out_dir = d.string("output.dir", "out/" + s.name);
  const std::string foam = d.string("seat.foam", "../foam/seat_foam_estimated.csv");
  s.foam_path = (std::filesystem::path(path).parent_path() / foam).lexically_normal().string();
  const io::FoamCurveFile curve = io::read_foam_curve(s.foam_path);
  s.foam_status = curve.status;
  s.seat.seat_pan->foam.curve = curve.curve;
  s.seat.backrest->foam.curve = curve.curve;
  s.seat.backrest->foam.shape = 5.0;  // docs/reference/experiment.md: backrest SHAPE 5
  // the builder's checks, named after the scenario file
  try {
    Model probe;
    generate::SeatSpec light = s.seat;  // a coarse copy: the checks, not the mesh
    light.seat_pan->element_size = light.seat_pan->length;
    light.backrest->element_size = light.backrest->length;
    generate::add_seat(probe, light);
  } catch (const InputError& e) {
    throw InputError(path, e.what());
  }
  return s;
}

}  // namespace seatfe::study
