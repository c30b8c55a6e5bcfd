// Body dimensions and segment masses (docs/theory/body.md, BD-1..3).
#include "seatfe/generate/anthropometry.hpp"

#include <cmath>

#include "seatfe/core/error.hpp"

namespace seatfe::generate {

Anthropometry scaled_anthropometry(double stature_m, double mass_kg) {
  if (!(stature_m >= 1.40 && stature_m <= 2.10))
    throw InputError("body",
                     "stature: expected 1.40 to 2.10 m, found " + std::to_string(stature_m));
  if (!(mass_kg >= 40.0 && mass_kg <= 150.0))
    throw InputError("body", "mass: expected 40 to 150 kg, found " + std::to_string(mass_kg));
  const double bmi = mass_kg / (stature_m * stature_m);
  if (bmi < 15.0 || bmi > 45.0)
    throw InputError("body", "stature and mass give a BMI of " + std::to_string(bmi) +
                                 ", outside 15 to 45 kg/m^2 where the scaling holds");
  const Anthropometry r;
  const double s = stature_m * 1000.0 / r.stature_mm;  // lengths (BD-2)
  // breadths and girths: mass ~ length x girth^2 at equal density (BD-2)
  const double g = s * std::sqrt((mass_kg / r.mass_kg) / s);
  Anthropometry a = r;
  a.stature_mm = stature_m * 1000.0;
  a.mass_kg = mass_kg;
  for (double* l : {&a.sitting_height, &a.buttock_knee_length, &a.buttock_popliteal_length,
                    &a.popliteal_height, &a.knee_height_sitting, &a.shoulder_elbow_length,
                    &a.foot_length, &a.thigh_length, &a.shank_length, &a.trunk_length})
    *l *= s;
  for (double* b :
       {&a.thigh_clearance, &a.hip_breadth_sitting, &a.bicristal_breadth, &a.buttock_depth,
        &a.biacromial_breadth, &a.thigh_circumference, &a.calf_circumference,
        &a.buttock_circumference, &a.it_distance, &a.tissue_under_it})
    *b *= g;
  // de Leva's lengths are for a 1741 mm reference, ANSUR's for the 1740 mm subject: both
  // scale with the same s, the 1 mm difference left as it is (0.06 %)
  return a;
}

const std::vector<NamedPerson>& named_people() {
  // the Hybrid III family's standing stature and total mass (49 CFR Part 572 subparts O, E and
  // the 95th male's specification; in inches and pounds there, BD-11)
  static const std::vector<NamedPerson> p = {
      {"female-5th", "5th percentile female",
       "Hybrid III 5th percentile female, 49 CFR 572 subpart O: 59.1 in, 108 lb", 1.501, 49.0},
      {"male-50th", "50th percentile male",
       "Hybrid III 50th percentile male, 49 CFR 572 subpart E: 69.0 in, 172.3 lb", 1.753, 78.2},
      {"male-95th", "95th percentile male", "Hybrid III 95th percentile male: 74 in, 223 lb", 1.880,
       101.2},
  };
  return p;
}

const NamedPerson* find_named_person(std::string_view name) {
  for (const NamedPerson& p : named_people())
    if (name == p.name) return &p;
  return nullptr;
}

const std::vector<Dimension>& body_dimensions() {
  using A = Anthropometry;
  static const std::vector<Dimension> d = {
      {"sitting_height", &A::sitting_height},
      {"buttock_knee_length", &A::buttock_knee_length},
      {"buttock_popliteal_length", &A::buttock_popliteal_length},
      {"popliteal_height", &A::popliteal_height},
      {"knee_height_sitting", &A::knee_height_sitting},
      {"thigh_clearance", &A::thigh_clearance},
      {"hip_breadth_sitting", &A::hip_breadth_sitting},
      {"bicristal_breadth", &A::bicristal_breadth},
      {"buttock_depth", &A::buttock_depth},
      {"biacromial_breadth", &A::biacromial_breadth},
      {"shoulder_elbow_length", &A::shoulder_elbow_length},
      {"thigh_circumference", &A::thigh_circumference},
      {"calf_circumference", &A::calf_circumference},
      {"foot_length", &A::foot_length},
      {"buttock_circumference", &A::buttock_circumference},
      {"it_distance", &A::it_distance},
      {"thigh_length", &A::thigh_length},
      {"shank_length", &A::shank_length},
      {"trunk_length", &A::trunk_length},
      {"tissue_under_it", &A::tissue_under_it}};
  return d;
}

void set_dimension(Anthropometry& a, std::string_view name, double mm) {
  for (const Dimension& d : body_dimensions())
    if (name == d.name) {
      if (!(mm > 0.0 && mm < 3000.0))
        throw InputError("", std::string(name) + ": expected a length in mm (0 to 3000), found " +
                                 std::to_string(mm));
      a.*d.member = mm;
      return;
    }
  std::string known;
  for (const Dimension& d : body_dimensions())
    known += (known.empty() ? "" : ", ") + std::string(d.name);
  throw InputError("",
                   "unknown body dimension \"" + std::string(name) + "\" (known: " + known + ")");
}

std::vector<SegmentMass> segment_masses(double mass_kg) {
  // Huang et al. (2015) shares as in the reference model (docs/reference/experiment.md) (BD-3)
  std::vector<SegmentMass> s = {{"head", 7.4, 0},
                                {"trunk", 51.5, 0},
                                {"left upper limb", 4.4, 0},
                                {"right upper limb", 4.4, 0},
                                {"left lower limb", 16.2, 0},
                                {"right lower limb", 16.2, 0}};
  double sum = 0.0;
  for (const auto& x : s) sum += x.share_pct;  // 100.1
  for (auto& x : s) {
    x.share_pct *= 100.0 / sum;  // normalised: the total is exact (BD-3)
    x.mass_kg = mass_kg * x.share_pct / 100.0;
  }
  return s;
}

}  // namespace seatfe::generate
