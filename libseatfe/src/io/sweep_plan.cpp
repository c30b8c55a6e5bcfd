// Sweep plans (docs/user-guide.md "Sweeps").
#include "seatfe/io/sweep_plan.hpp"

#include <cstdio>
#include <set>
#include <variant>

#include "seatfe/core/error.hpp"
#include "seatfe/io/toml_reader.hpp"

namespace seatfe::io {
namespace {

/// A list of angles (one number or an array), each within [lo, hi].
std::vector<double> angles(const TomlDocument& d, const std::string& key, double fallback,
                           double lo, double hi) {
  std::vector<double> out;
  const auto it = d.values.find(key);
  if (it == d.values.end()) return {fallback};
  if (const auto* v = std::get_if<std::vector<double>>(&it->second.v))
    out = *v;
  else
    out = {d.number(key)};
  if (out.empty()) throw InputError(d.where(key), key + ": expected at least one angle");
  for (double a : out)
    if (!(a >= lo && a <= hi))
      throw InputError(d.where(key), key + ": expected angles from " + std::to_string(int(lo)) +
                                         " to " + std::to_string(int(hi)) + " degrees, got " +
                                         std::to_string(a));
  return out;
}

SweepPlan plan_from(const TomlDocument& d) {
  const std::string& source = d.source;
  SweepPlan p;
  p.source = source;
  std::vector<std::string> known{"name",           "seats.spa_deg",     "seats.sp2ba_deg",
                                 "body.coarse",    "body.mesh_density", "solver.method",
                                 "solver.settle_s"};
  std::set<std::string> ids;
  for (const auto& [key, v] : d.values)
    if (key.rfind("people.", 0) == 0) {
      const std::size_t dot = key.find('.', 7);
      if (dot == std::string::npos)
        throw InputError(d.where(key), key +
                                           ": expected a table [people.ID] with stature_m and "
                                           "mass_kg");
      ids.insert(key.substr(7, dot - 7));
    }
  for (const std::string& id : ids)
    for (const char* k : {".label", ".stature_m", ".mass_kg"}) known.push_back("people." + id + k);
  d.only(known);
  p.name = d.string("name", "sweep");
  if (ids.empty())
    throw InputError(source,
                     "expected at least one person, a table [people.ID] with stature_m "
                     "and mass_kg");
  for (const std::string& id : ids) {
    SweepPerson q;
    q.id = id;
    const std::string k = "people." + id;
    q.label = d.string(k + ".label", "");
    if (!d.has(k + ".stature_m") || !d.has(k + ".mass_kg"))
      throw InputError(d.where(d.has(k + ".stature_m") ? k + ".stature_m" : k + ".mass_kg"),
                       std::string("[").append(k).append("]: expected both stature_m and mass_kg"));
    q.stature_m = d.number(k + ".stature_m");
    q.mass_kg = d.number(k + ".mass_kg");
    if (!(q.stature_m >= 1.3 && q.stature_m <= 2.2))
      throw InputError(d.where(k + ".stature_m"), k + ".stature_m: expected 1.3 to 2.2 m");
    if (!(q.mass_kg >= 35.0 && q.mass_kg <= 160.0))
      throw InputError(d.where(k + ".mass_kg"), k + ".mass_kg: expected 35 to 160 kg");
    p.people.push_back(q);
  }
  p.spa_deg = angles(d, "seats.spa_deg", 0.0, -5.0, 30.0);
  p.sp2ba_deg = angles(d, "seats.sp2ba_deg", 100.0, 85.0, 130.0);
  p.coarse = d.boolean("body.coarse", false);
  p.mesh_density = d.number("body.mesh_density", 1.0);
  if (!(p.mesh_density >= 0.01 && p.mesh_density <= 30.0))
    throw InputError(d.where("body.mesh_density"), "body.mesh_density: expected 0.01 to 30");
  p.method = d.string("solver.method", "quasi-static");
  if (p.method != "quasi-static" && p.method != "explicit")
    throw InputError(
        d.where("solver.method"),
        "solver.method: expected \"quasi-static\" or \"explicit\", got \"" + p.method + "\"");
  p.settle_s = d.number("solver.settle_s", 1.0);
  if (!(p.settle_s > 0.0 && p.settle_s <= 10.0))
    throw InputError(d.where("solver.settle_s"), "solver.settle_s: expected 0 to 10 s");
  return p;
}

}  // namespace

SweepPlan read_sweep_plan(const std::string& path) { return plan_from(read_toml_file(path)); }

SweepPlan parse_sweep_plan(const std::string& text, const std::string& source) {
  return plan_from(parse_toml(text, source));
}

std::vector<SweepCase> sweep_cases(const SweepPlan& plan) {
  std::vector<SweepCase> out;
  for (const SweepPerson& q : plan.people)
    for (double a : plan.spa_deg)
      for (double b : plan.sp2ba_deg) {
        char name[160];
        std::snprintf(name, sizeof name, "%s_SPA%g_SP2BA%g", q.id.c_str(), a, b);
        out.push_back({name, q, a, b});
      }
  return out;
}

}  // namespace seatfe::io
