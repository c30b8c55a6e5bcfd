// Body dimensions and segment masses (docs/theory/body.md, BD-1..3).
#include "seatfe/build/anthropometry.hpp"

#include <cmath>

#include "seatfe/core/error.hpp"

namespace seatfe::build {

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

std::vector<SegmentMass> segment_masses(double mass_kg) {
  // Huang et al. (2015) shares as in the reference model (experiment.md) (BD-3)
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

}  // namespace seatfe::build
