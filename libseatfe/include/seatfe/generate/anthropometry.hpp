#pragma once
// Body dimensions of a seated adult from stature and mass (docs/theory/body.md, BD-1..3):
// ANSUR II means for the reference subject, scaled to another stature and mass; segment
// lengths after de Leva (1996); segment mass shares after Huang et al. (2015) as the reference
// study used them. Overrides let a user give measured dimensions.
#include <string>
#include <string_view>
#include <vector>

namespace seatfe::generate {

/// Dimensions in mm (mass in kg). Defaults: the reference subject, 1.74 m and 80 kg.
struct Anthropometry {
  double stature_mm = 1740.0;
  double mass_kg = 80.0;
  // ANSUR II (2012), males 1.72-1.76 m and 76-83 kg, n = 230 (docs/reference/physics.md)
  double sitting_height = 909.0;
  double buttock_knee_length = 609.0;
  double buttock_popliteal_length = 497.0;
  double popliteal_height = 428.0;
  double knee_height_sitting = 548.0;
  double thigh_clearance = 176.0;
  double hip_breadth_sitting = 368.0;
  double bicristal_breadth = 270.0;
  double buttock_depth = 236.0;
  double biacromial_breadth = 411.0;
  double shoulder_elbow_length = 360.0;
  double thigh_circumference = 607.0;
  double calf_circumference = 383.0;
  double foot_length = 268.0;
  double buttock_circumference = 991.0;
  // pressure maps of 63 men: 112 +/- 9 mm (docs/reference/physics.md)
  double it_distance = 112.0;
  // de Leva (1996), male, reference stature 1741 mm
  double thigh_length = 422.0;
  double shank_length = 434.0;
  double trunk_length = 532.0;  ///< suprasternale to mid hip joint
  // the reference model: about 40 mm under each IT before loading (docs/reference/experiment.md)
  double tissue_under_it = 40.0;
};

/// The reference subject's dimensions scaled to stature `stature_m` and mass `mass_kg` (BD-2):
/// lengths and heights with the stature, breadths, depths and circumferences with
/// sqrt((m / m0) / (S / S0)) on top, the IT distance and tissue thickness with the breadths.
/// Throws InputError outside 1.40-2.10 m or 40-150 kg, or for a BMI outside 15-45.
Anthropometry scaled_anthropometry(double stature_m, double mass_kg);

/// One named dimension of Anthropometry (mm), for overrides from scenario files and the
/// command line: `name` is the member's name ("thigh_circumference").
struct Dimension {
  const char* name;
  double Anthropometry::*member;
};
/// Every dimension a user may give, in the struct's order (mass and stature excluded: they
/// are the scaling's inputs).
const std::vector<Dimension>& body_dimensions();
/// Sets dimension `name` to `mm` (BD-2: a measured dimension replaces the scaled one). Throws
/// InputError naming the dimension: an unknown name (the known ones listed), or a value that is
/// not a positive length under 3000 mm.
void set_dimension(Anthropometry& a, std::string_view name, double mm);

/// A named size of person for studies of a population (body.md BD-11): the stature and mass of
/// a standard anthropometric test device of that percentile, with its source.
struct NamedPerson {
  const char* name;    ///< "female-5th", "male-50th", "male-95th"
  const char* label;   ///< "5th percentile female"
  const char* source;  ///< where the stature and mass are given
  double stature_m, mass_kg;
};
/// Every named person, smallest first.
const std::vector<NamedPerson>& named_people();
/// The named person `name`, or nullptr when there is none of that name.
const NamedPerson* find_named_person(std::string_view name);

struct SegmentMass {
  std::string segment;  ///< "head", "trunk", "left upper limb", ...
  double share_pct = 0.0;
  double mass_kg = 0.0;
};

/// The segment masses (BD-3): Huang et al. (2015) shares as the reference model used them
/// (head 7.4 %, each upper limb 4.4 %, trunk 51.5 %, each lower limb 16.2 %), which add to
/// 100.1 %; they are divided by their sum so the total is the body mass exactly.
std::vector<SegmentMass> segment_masses(double mass_kg);

}  // namespace seatfe::generate
