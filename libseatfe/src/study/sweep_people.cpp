// The named people of sweep plans (docs/theory/body.md BD-11).
#include <string>

#include "seatfe/core/error.hpp"
#include "seatfe/generate/anthropometry.hpp"
#include "seatfe/study/sweep.hpp"

namespace seatfe::study {

void resolve_sweep_people(io::SweepPlan& plan) {
  auto resolve = [](io::SweepPerson& q) {
    if (q.percentile.empty()) return;
    const generate::NamedPerson* p = generate::find_named_person(q.percentile);
    if (!p) {
      std::string known;
      for (const auto& n : generate::named_people())
        known += std::string(known.empty() ? "" : ", ") + "\"" + n.name + "\"";
      throw InputError(q.where, "people." + q.id + ".percentile: expected one of " + known +
                                    ", got \"" + q.percentile + "\"");
    }
    q.stature_m = p->stature_m;
    q.mass_kg = p->mass_kg;
    if (q.label.empty()) q.label = std::string(p->label) + " (" + p->source + ")";
  };
  for (auto& q : plan.people) resolve(q);
  for (auto& c : plan.listed) resolve(c.person);
}

}  // namespace seatfe::study
