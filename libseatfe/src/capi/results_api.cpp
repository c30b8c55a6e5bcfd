// The C API's results and outputs (docs/c-api.md): the last run's state, interface and support
// forces, pressure maps, metrics, and the files the command line writes too.
#include <cstring>
#include <string>

#include "handle.hpp"
#include "seatfe/io/frame_json.hpp"
#include "seatfe/io/keyword_writer.hpp"
#include "seatfe/io/png_writer.hpp"
#include "seatfe/io/vtu_writer.hpp"

namespace seatfe::capi {

namespace {

/// A read of the last run's results: a live, idle handle that has been run.
class Results : public Use {
 public:
  Results(const seatfe_model* m, const char* fn) : Use(m, fn) {
    if (status() == SEATFE_OK && !(**this).have_results)
      st_ =
          fail(SEATFE_ERROR_NOT_AVAILABLE, std::string(fn) + ": no results yet (seatfe_run first)");
  }
  seatfe_status check() const { return status() ? status() : st_; }

 private:
  seatfe_status st_ = SEATFE_OK;
};

/// A read of a seating model's frame.
class SeatingResults : public Results {
 public:
  SeatingResults(const seatfe_model* m, const char* fn) : Results(m, fn) {
    if (Results::check() == SEATFE_OK && !(**this).frame)
      st_ = fail(SEATFE_ERROR_NOT_AVAILABLE,
                 std::string(fn) + ": '" + (**this).name +
                     "' is not a seating model (seatfe_load_scenario, seatfe_build_seating)");
  }
  seatfe_status check() const { return Results::check() ? Results::check() : st_; }

 private:
  seatfe_status st_ = SEATFE_OK;
};

seatfe_status support_of(seatfe_support s, const char* fn, measure::Support& out) {
  switch (s) {
    case SEATFE_SEAT_BACK:
      out = measure::Support::SeatBack;
      return SEATFE_OK;
    case SEATFE_SEAT_PAN:
      out = measure::Support::SeatPan;
      return SEATFE_OK;
    case SEATFE_FOOT_SUPPORT:
      out = measure::Support::FootSupport;
      return SEATFE_OK;
    case SEATFE_SUPPORT_MAX_ENUM:
      break;
  }
  return fail(SEATFE_ERROR_INVALID_ARGUMENT,
              std::string(fn) + ": unknown support " + std::to_string(static_cast<int>(s)) +
                  " (SEATFE_SEAT_BACK, SEATFE_SEAT_PAN or SEATFE_FOOT_SUPPORT)");
}

/// The map of SB or SP (the foot support has none).
seatfe_status map_of(const seatfe_model& m, seatfe_support s, const char* fn,
                     const measure::PressureMap*& out) {
  measure::Support sup{};
  if (auto st = support_of(s, fn, sup)) return st;
  const auto it = m.frame->maps.find(measure::support_code(sup));
  if (it == m.frame->maps.end())
    return fail(SEATFE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": the " +
                                                   measure::support_code(sup) +
                                                   " has no pressure mat (only SB and SP do)");
  out = &it->second;
  return SEATFE_OK;
}

/// Writers report a file they cannot write as an output error.
template <class F>
seatfe_status write_output(const char* fn, F&& f) {
  try {
    f();
    return SEATFE_OK;
  } catch (const InputError& e) {
    return fail(SEATFE_ERROR_OUTPUT, std::string(fn) + ": " + e.what());
  }
}

}  // namespace

}  // namespace seatfe::capi

using namespace seatfe;
using capi::fail;
using capi::guarded;
using capi::need;

extern "C" {

seatfe_status seatfe_run_time(const seatfe_model* model, double* time, long* cycles, int* ok) {
  return guarded("seatfe_run_time", [&] {
    capi::Results m(model, "seatfe_run_time");
    if (m.check()) return m.check();
    if (time) *time = m->result.time;
    if (cycles) *cycles = m->result.cycles;
    if (ok) *ok = m->result.ok ? 1 : 0;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_energies(const seatfe_model* model, double* kinetic, double* internal,
                              double* external_work) {
  return guarded("seatfe_energies", [&] {
    capi::Results m(model, "seatfe_energies");
    if (m.check()) return m.check();
    if (kinetic) *kinetic = m->result.energy.kinetic;
    if (internal) *internal = m->result.energy.internal;
    if (external_work) *external_work = m->result.energy.external_work;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_displacements(const seatfe_model* model, double* u, size_t capacity,
                                   size_t* needed) {
  return guarded("seatfe_displacements", [&] {
    capi::Results m(model, "seatfe_displacements");
    if (m.check()) return m.check();
    return capi::copy_out(m->u.data(), m->u.size(), u, capacity, needed, "seatfe_displacements");
  });
}

seatfe_status seatfe_interface_count(const seatfe_model* model, size_t* count) {
  return guarded("seatfe_interface_count", [&] {
    capi::Results m(model, "seatfe_interface_count");
    if (m.check()) return m.check();
    if (auto s = need(count, "seatfe_interface_count", "count")) return s;
    *count = m->result.contacts.size();
    return SEATFE_OK;
  });
}

seatfe_status seatfe_interface_force(const seatfe_model* model, size_t index, long long* id,
                                     int* is_rigid_wall, double force_on_master[3],
                                     int* active_nodes) {
  return guarded("seatfe_interface_force", [&] {
    const char* fn = "seatfe_interface_force";
    capi::Results m(model, fn);
    if (m.check()) return m.check();
    if (auto s = need(force_on_master, fn, "force_on_master")) return s;
    const auto& c = m->result.contacts;
    if (index >= c.size())
      return fail(SEATFE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": index " +
                                                     std::to_string(index) + " but the model has " +
                                                     std::to_string(c.size()) + " interfaces");
    const auto& r = c[index];
    if (id) *id = static_cast<long long>(r.id);
    if (is_rigid_wall) *is_rigid_wall = r.kind == "rigid_wall" ? 1 : 0;
    for (int k = 0; k < 3; ++k) force_on_master[k] = r.force_on_master[k];
    if (active_nodes) *active_nodes = r.active_nodes;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_reaction_count(const seatfe_model* model, size_t* count) {
  return guarded("seatfe_reaction_count", [&] {
    capi::Results m(model, "seatfe_reaction_count");
    if (m.check()) return m.check();
    if (auto s = need(count, "seatfe_reaction_count", "count")) return s;
    *count = m->result.reactions.size();
    return SEATFE_OK;
  });
}

seatfe_status seatfe_reaction(const seatfe_model* model, size_t index, long long* set_id,
                              double force[3]) {
  return guarded("seatfe_reaction", [&] {
    const char* fn = "seatfe_reaction";
    capi::Results m(model, fn);
    if (m.check()) return m.check();
    if (auto s = need(force, fn, "force")) return s;
    const auto& r = m->result.reactions;
    if (index >= r.size())
      return fail(SEATFE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": index " +
                                                     std::to_string(index) + " but the model has " +
                                                     std::to_string(r.size()) + " reactions");
    if (set_id) *set_id = static_cast<long long>(r[index].set_id);
    for (int k = 0; k < 3; ++k) force[k] = r[index].force[k];
    return SEATFE_OK;
  });
}

seatfe_status seatfe_support_force(const seatfe_model* model, seatfe_support support,
                                   seatfe_axes axes, double force[3]) {
  return guarded("seatfe_support_force", [&] {
    const char* fn = "seatfe_support_force";
    capi::SeatingResults m(model, fn);
    if (m.check()) return m.check();
    if (auto s = need(force, fn, "force")) return s;
    measure::Support sup{};
    if (auto s = capi::support_of(support, fn, sup)) return s;
    if (axes != SEATFE_GLOBAL && axes != SEATFE_LOCAL)
      return fail(SEATFE_ERROR_INVALID_ARGUMENT,
                  std::string(fn) + ": axes must be SEATFE_GLOBAL or SEATFE_LOCAL");
    const measure::SupportForce& f = (*m->frame->forces)[sup];
    force[1] = f.global.y();  // the local frames turn about y (MS-1)
    force[0] = axes == SEATFE_GLOBAL ? f.global.x() : f.l.fx;
    force[2] = axes == SEATFE_GLOBAL ? f.global.z() : f.l.fz;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_force_sums(const seatfe_model* model, double* sum_fx, double* sum_fz,
                                double* body_weight) {
  return guarded("seatfe_force_sums", [&] {
    capi::SeatingResults m(model, "seatfe_force_sums");
    if (m.check()) return m.check();
    const auto& f = *m->frame->forces;
    if (sum_fx) *sum_fx = f.sum_fx;
    if (sum_fz) *sum_fz = f.sum_fz;
    if (body_weight) *body_weight = f.body_weight_n;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_pressure_map(const seatfe_model* model, seatfe_support support, double* kpa,
                                  size_t capacity, int* rows, int* cols, double* pitch_mm) {
  return guarded("seatfe_pressure_map", [&] {
    const char* fn = "seatfe_pressure_map";
    capi::SeatingResults m(model, fn);
    if (m.check()) return m.check();
    const measure::PressureMap* map = nullptr;
    if (auto s = capi::map_of(*m, support, fn, map)) return s;
    if (rows) *rows = map->rows;
    if (cols) *cols = map->cols;
    if (pitch_mm) *pitch_mm = map->pitch;
    if (kpa == nullptr && capacity == 0) return SEATFE_OK;  // the size only
    std::size_t needed = 0;
    return capi::copy_out(map->kpa.data(), map->kpa.size(), kpa, capacity, &needed, fn);
  });
}

seatfe_status seatfe_metric_count(const seatfe_model* model, size_t* count) {
  return guarded("seatfe_metric_count", [&] {
    capi::SeatingResults m(model, "seatfe_metric_count");
    if (m.check()) return m.check();
    if (auto s = need(count, "seatfe_metric_count", "count")) return s;
    *count = m->frame->metrics.size();
    return SEATFE_OK;
  });
}

seatfe_status seatfe_metric_at(const seatfe_model* model, size_t index, const char** name,
                               double* value) {
  return guarded("seatfe_metric_at", [&] {
    const char* fn = "seatfe_metric_at";
    capi::SeatingResults m(model, fn);
    if (m.check()) return m.check();
    const auto& ms = m->frame->metrics;
    if (index >= ms.size())
      return fail(SEATFE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": index " +
                                                     std::to_string(index) + " but there are " +
                                                     std::to_string(ms.size()) + " measures");
    if (name) *name = ms[index].first.c_str();
    if (value) *value = ms[index].second;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_metric(const seatfe_model* model, const char* name, double* value) {
  return guarded("seatfe_metric", [&] {
    const char* fn = "seatfe_metric";
    capi::SeatingResults m(model, fn);
    if (m.check()) return m.check();
    if (auto s = need(name, fn, "name")) return s;
    if (auto s = need(value, fn, "value")) return s;
    const auto v = m->frame->get(name);
    if (!v)
      return fail(SEATFE_ERROR_INVALID_ARGUMENT,
                  std::string(fn) + ": no measure named '" + name +
                      "' (seatfe_metric_at lists them; e.g. PP_SP_kPa, ROI20_R_pct)");
    *value = *v;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_write_vtu(const seatfe_model* model, const char* path) {
  return guarded("seatfe_write_vtu", [&] {
    const char* fn = "seatfe_write_vtu";
    capi::Results m(model, fn);
    if (m.check()) return m.check();
    if (auto s = need(path, fn, "path")) return s;
    const auto& f = m->fields;
    return capi::write_output(fn, [&] {
      io::write_vtu(path, m->model(),
                    {&m->u, &m->v, &f.stress, f.contact_force.empty() ? nullptr : &f.contact_force,
                     f.contact_pressure.empty() ? nullptr : &f.contact_pressure});
    });
  });
}

seatfe_status seatfe_write_deck(const seatfe_model* model, const char* path) {
  return guarded("seatfe_write_deck", [&] {
    capi::Use m(model, "seatfe_write_deck");
    if (m.status()) return m.status();
    if (auto s = need(path, "seatfe_write_deck", "path")) return s;
    return capi::write_output("seatfe_write_deck",
                              [&] { io::write_keyword_file(m->model(), path); });
  });
}

seatfe_status seatfe_write_frame_json(const seatfe_model* model, const char* path) {
  return guarded("seatfe_write_frame_json", [&] {
    capi::SeatingResults m(model, "seatfe_write_frame_json");
    if (m.check()) return m.check();
    if (auto s = need(path, "seatfe_write_frame_json", "path")) return s;
    return capi::write_output("seatfe_write_frame_json",
                              [&] { io::write_frame_json_file(*m->frame, path); });
  });
}

seatfe_status seatfe_write_pressure_png(const seatfe_model* model, seatfe_support support,
                                        const char* path) {
  return guarded("seatfe_write_pressure_png", [&] {
    const char* fn = "seatfe_write_pressure_png";
    capi::SeatingResults m(model, fn);
    if (m.check()) return m.check();
    if (auto s = need(path, fn, "path")) return s;
    const measure::PressureMap* map = nullptr;
    if (auto s = capi::map_of(*m, support, fn, map)) return s;
    return capi::write_output(
        fn, [&] { io::write_pressure_png(path, *map, 8, 0.0, m->frame->threshold_kpa); });
  });
}

}  // extern "C"
