#pragma once
// A sweep plan (docs/user-guide.md "Sweeps"): the people, the seats and the solver of a study
// of many configurations, in the TOML subset of the scenario files. The cases are the cross
// product of the people and the seats' angle lists.
#include <string>
#include <vector>

namespace seatfe::io {

struct SweepPerson {
  std::string id;     ///< the table's name, [people.ID]
  std::string label;  ///< free text ("50th percentile male"), may be empty
  double stature_m = 0.0, mass_kg = 0.0;
};

struct SweepPlan {
  std::string source;  ///< the file
  std::string name;
  std::vector<SweepPerson> people;  ///< in the file's order of ids (sorted)
  std::vector<double> spa_deg, sp2ba_deg;
  bool coarse = false;                  ///< the coarse body (about 15k elements)
  double mesh_density = 1.0;            ///< on the body's element count (study.md ST-9)
  std::string method = "quasi-static";  ///< "quasi-static" (settle, then Newton) or "explicit"
  double settle_s = 1.0;
};

/// One case of the plan: a person on a seat, named PERSON_SPA<a>_SP2BA<b>.
struct SweepCase {
  std::string name;
  SweepPerson person;
  double spa_deg = 0.0, sp2ba_deg = 100.0;
};

/// Reads and checks a plan; InputError naming the file, line and key and what was expected.
SweepPlan read_sweep_plan(const std::string& path);
SweepPlan parse_sweep_plan(const std::string& text, const std::string& source);

/// The cross product: people outermost, then SPA, then SP2BA.
std::vector<SweepCase> sweep_cases(const SweepPlan& plan);

}  // namespace seatfe::io
