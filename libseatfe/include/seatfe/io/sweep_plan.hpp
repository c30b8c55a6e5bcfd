#pragma once
// A sweep plan (docs/user-guide.md "Sweeps"): the people, the seats and the solver of a study
// of many configurations, in TOML as the scenario files. The cases are the cross
// product of the people and the seats' lists (angles, foam stiffness, foot support) unless the
// plan lists its cases.
#include <cmath>
#include <string>
#include <vector>

namespace seatfe::io {

struct SweepPerson {
  std::string id;     ///< the table's name, [people.ID]
  std::string label;  ///< free text ("50th percentile male"), may be empty
  /// a named size ("male-50th"; study::resolve_sweep_people fills stature and mass from the
  /// body builder's table), empty where stature and mass are given
  std::string percentile;
  std::string where;  ///< "file:line" of the person's first key (for messages)
  double stature_m = 0.0, mass_kg = 0.0;
};

/// One seat setting: the angles, the foam's stiffness and the foot support.
struct SweepSeat {
  double spa_deg = 0.0, sp2ba_deg = 100.0;
  double foam_stiffness = 1.0;  ///< factor on both cushions' calibrated foam stress
  /// a fixed foot support raise (mm); NaN: the calibration's rule or raise (study.md ST-10)
  double foot_support_raise_mm = std::nan("");
};

/// One case of the plan: a person on a seat, named PERSON_SPA<a>_SP2BA<b> (then _FOAM<f>
/// where the plan varies the foam, _FS<mm> where it sets the foot support), or as listed.
struct SweepCase {
  std::string name;
  SweepPerson person;
  double spa_deg = 0.0, sp2ba_deg = 100.0;
  double foam_stiffness = 1.0;
  double foot_support_raise_mm = std::nan("");
};

struct SweepPlan {
  std::string source;  ///< the file
  std::string name;
  std::vector<SweepPerson> people;  ///< in the file's order of ids (sorted)
  std::vector<double> spa_deg, sp2ba_deg, foam_stiffness, foot_support_raise_mm;
  /// the cases [cases.NAME] lists (then no cross product), in the order of their names
  std::vector<SweepCase> listed;
  bool coarse = false;                  ///< the coarse body (about 15k elements)
  double mesh_density = 1.0;            ///< on the body's element count (study.md ST-9)
  std::string method = "quasi-static";  ///< "quasi-static" (settle, then Newton) or "explicit"
  double settle_s = 1.0;
  /// a case starts from the settled state of the nearest finished case of the same person
  /// and SP2BA (study.md ST-13), its settle then `warm_settle_s` long
  bool warm_start = false;
  double warm_settle_s = 0.4;
  double warm_max_spa_step_deg = 10.0;  ///< the farthest neighbour a case starts from
  /// [outputs]: the folder (empty: out/sweep_NAME; `--out` overrides it) and whether each case
  /// writes its pressure maps as PNG beside its frame
  std::string out_dir;
  bool maps = true;
};

/// Reads and checks a plan; InputError naming the file, line and key and what was expected.
SweepPlan read_sweep_plan(const std::string& path);
SweepPlan parse_sweep_plan(const std::string& text, const std::string& source);

/// The cases: those listed, or the cross product (people outermost, then SPA, SP2BA, foam,
/// foot support).
std::vector<SweepCase> sweep_cases(const SweepPlan& plan);

}  // namespace seatfe::io
