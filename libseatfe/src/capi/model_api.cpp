// The C API's models (docs/c-api.md): loading decks and scenarios, building seating models,
// the solver settings, running with progress and cancel, freeing.
#include <cmath>
#include <filesystem>
#include <string>

#include "handle.hpp"
#include "seatfe/contact/contact_system.hpp"
#include "seatfe/generate/anthropometry.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "seatfe/study/case_setup.hpp"
#include "seatfe/study/scenario.hpp"
#include "seatfe/study/seating_run.hpp"

namespace seatfe::capi {

namespace {

std::string data_folder(const char* data_dir) {
  return data_dir ? std::string(data_dir) : std::string(SEATFE_DATA_DIR);
}

/// Calibration, coarse body and the build shared by both seating constructors (ST-1, ST-4).
std::unique_ptr<seatfe_model> build_case(study::SeatingCase c, const std::string& data, int flags) {
  if (flags & SEATFE_COARSE_BODY) study::use_coarse_body(c);
  study::apply_calibration(data + "/calibration/seatfe_calibration.toml", c);
  auto m = std::make_unique<seatfe_model>();
  m->seating = std::make_unique<study::SeatingModel>(study::build_seating_model(c));
  m->name = m->seating->name.empty() ? c.name : m->seating->name;
  m->default_solver = SEATFE_SOLVER_QUASI_STATIC;  // the static equilibrium (ST-2)
  return m;
}

seatfe_status check_flags(int flags, const char* fn) {
  if (flags & ~SEATFE_COARSE_BODY)
    return fail(SEATFE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": unknown flags " +
                                                   std::to_string(flags) +
                                                   " (only SEATFE_COARSE_BODY = 1 is defined)");
  return SEATFE_OK;
}

/// Forwards progress to the C callback; stops when it returns non-zero or seatfe_cancel was
/// called.
class CallbackObserver : public solve::Observer {
 public:
  CallbackObserver(seatfe_progress_fn cb, void* user, std::atomic<bool>& cancel)
      : cb_(cb), user_(user), cancel_(cancel) {}
  void progress(const solve::Progress& p) override {
    if (!cb_ || stop_) return;
    const seatfe_progress cp{p.phase.c_str(),
                             p.time,
                             p.end_time,
                             p.cycle,
                             p.dt,
                             p.energy.kinetic,
                             p.energy.internal,
                             p.energy.external_work,
                             p.dr_ratio};
    if (cb_(&cp, user_) != 0) stop_ = true;
  }
  bool stop_requested() override { return stop_ || cancel_.load(std::memory_order_relaxed); }

 private:
  seatfe_progress_fn cb_;
  void* user_;
  std::atomic<bool>& cancel_;
  bool stop_ = false;
};

/// The state and measures of `solver` after its run, kept in m.
template <class S>
void keep_results(seatfe_model& m, const Model& model, const S& solver,
                  const study::SeatingModel* seating) {
  m.u = solver.displacement();
  if constexpr (std::is_same_v<S, solve::ExplicitSolver>)
    m.v = solver.velocity();
  else
    m.v.assign(m.u.size(), 0.0);
  m.fields = solve::state_fields(model, solver, m.u);
  m.have_results = true;
  if (seating && solver.contact()) {  // what the experiment measures (ST-3)
    const auto tissue = study::measure_tissue_under_its(*seating, m.u);
    m.frame = study::seating_frame(*seating, *solver.contact(), tissue);
  }
}

/// One run with solver S on `model`, the results kept in m (the last good state on failure);
/// returns the solver, for a run that goes on from its state.
template <class S, class Options>
std::unique_ptr<S> run_with(seatfe_model& m, const Model& model, Options opt, solve::Observer& obs,
                            const study::SeatingModel* seating) {
  auto solver = std::make_unique<S>(model, opt);
  m.result = solver->run(&obs);
  keep_results(m, model, *solver, seating);
  return solver;
}

}  // namespace

}  // namespace seatfe::capi

using namespace seatfe;
using capi::fail;
using capi::guarded;
using capi::need;
using capi::Use;

extern "C" {

seatfe_status seatfe_load_deck(const char* path, seatfe_model** model) {
  return guarded("seatfe_load_deck", [&] {
    if (auto s = need(model, "seatfe_load_deck", "the model pointer")) return s;
    *model = nullptr;
    if (auto s = need(path, "seatfe_load_deck", "the deck path")) return s;
    auto m = std::make_unique<seatfe_model>();
    m->deck = io::read_keyword_file(path);
    contact::push_out_initial_penetrations(m->deck);  // as `seatfe solve` does (IGNORE = 0)
    m->name = std::filesystem::path(path).stem().string();
    m->default_solver =
        m->deck.controls.implicit ? SEATFE_SOLVER_QUASI_STATIC : SEATFE_SOLVER_EXPLICIT;
    *model = capi::register_model(std::move(m));
    return SEATFE_OK;
  });
}

seatfe_status seatfe_load_scenario(const char* path, const char* data_dir, int flags,
                                   seatfe_model** model) {
  return guarded("seatfe_load_scenario", [&] {
    if (auto s = need(model, "seatfe_load_scenario", "the model pointer")) return s;
    *model = nullptr;
    if (auto s = need(path, "seatfe_load_scenario", "the scenario path")) return s;
    if (auto s = capi::check_flags(flags, "seatfe_load_scenario")) return s;
    const study::Scenario scn = study::read_scenario(path);
    auto m = capi::build_case(study::case_from_scenario(scn), capi::data_folder(data_dir), flags);
    m->default_solver = scn.method == "explicit"        ? SEATFE_SOLVER_EXPLICIT
                        : scn.method == "implicit-only" ? SEATFE_SOLVER_IMPLICIT_ONLY
                                                        : SEATFE_SOLVER_QUASI_STATIC;
    *model = capi::register_model(std::move(m));
    return SEATFE_OK;
  });
}

namespace {
/// Both seating builders from angles; `fn` names the one called in messages.
seatfe_status build_seating(const char* fn, double spa_deg, double sp2ba_deg, double stature_m,
                            double mass_kg, size_t n_dims, const char* const* names,
                            const double* mm, const char* data_dir, int flags,
                            seatfe_model** model) {
  return guarded(fn, [&] {
    if (auto s = need(model, fn, "the model pointer")) return s;
    *model = nullptr;
    if (n_dims > 0) {
      if (auto st = need(names, fn, "the dimension names")) return st;
      if (auto st = need(mm, fn, "the dimension values")) return st;
    }
    if (auto s = capi::check_flags(flags, fn)) return s;
    if (!std::isfinite(spa_deg) || !std::isfinite(sp2ba_deg))
      return fail(SEATFE_ERROR_INVALID_ARGUMENT,
                  std::string(fn) + ": the seat angles must be finite");
    if (!(stature_m > 0.5 && stature_m < 2.5))
      return fail(SEATFE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": stature " +
                                                     std::to_string(stature_m) +
                                                     " m is outside 0.5..2.5 m (give metres)");
    if (!(mass_kg > 10.0 && mass_kg < 300.0))
      return fail(SEATFE_ERROR_INVALID_ARGUMENT, std::string(fn) + ": mass " +
                                                     std::to_string(mass_kg) +
                                                     " kg is outside 10..300 kg (give kilograms)");
    const std::string data = capi::data_folder(data_dir);
    study::SeatingCase c = study::case_from_angles(spa_deg, sp2ba_deg, stature_m, mass_kg,
                                                   data + "/foam/seat_foam_estimated.csv");
    for (size_t k = 0; k < n_dims; ++k) {  // measured dimensions replace the scaled (BD-2)
      if (!names[k])
        return fail(SEATFE_ERROR_NULL_ARGUMENT,
                    std::string(fn) + ": dimension name " + std::to_string(k) + " is NULL");
      generate::set_dimension(c.body.dims, names[k], mm[k]);
    }
    auto m = capi::build_case(std::move(c), data, flags);
    *model = capi::register_model(std::move(m));
    return SEATFE_OK;
  });
}
}  // namespace

seatfe_status seatfe_build_seating(double spa_deg, double sp2ba_deg, double stature_m,
                                   double mass_kg, const char* data_dir, int flags,
                                   seatfe_model** model) {
  return build_seating("seatfe_build_seating", spa_deg, sp2ba_deg, stature_m, mass_kg, 0, nullptr,
                       nullptr, data_dir, flags, model);
}

seatfe_status seatfe_build_seating_dims(double spa_deg, double sp2ba_deg, double stature_m,
                                        double mass_kg, size_t n_dims, const char* const* names,
                                        const double* mm, const char* data_dir, int flags,
                                        seatfe_model** model) {
  return build_seating("seatfe_build_seating_dims", spa_deg, sp2ba_deg, stature_m, mass_kg, n_dims,
                       names, mm, data_dir, flags, model);
}

seatfe_status seatfe_free(seatfe_model* model) {
  return guarded("seatfe_free", [&] {
    if (!model) return SEATFE_OK;
    return capi::unregister_and_free(model);
  });
}

seatfe_status seatfe_model_name(const seatfe_model* model, const char** name) {
  return guarded("seatfe_model_name", [&] {
    Use m(model, "seatfe_model_name", Use::WhileRunning);
    if (m.status()) return m.status();
    if (auto s = need(name, "seatfe_model_name", "name")) return s;
    *name = m->name.c_str();
    return SEATFE_OK;
  });
}

seatfe_status seatfe_node_count(const seatfe_model* model, size_t* count) {
  return guarded("seatfe_node_count", [&] {
    Use m(model, "seatfe_node_count", Use::WhileRunning);
    if (m.status()) return m.status();
    if (auto s = need(count, "seatfe_node_count", "count")) return s;
    *count = m->model().num_nodes();
    return SEATFE_OK;
  });
}

seatfe_status seatfe_element_count(const seatfe_model* model, size_t* count) {
  return guarded("seatfe_element_count", [&] {
    Use m(model, "seatfe_element_count", Use::WhileRunning);
    if (m.status()) return m.status();
    if (auto s = need(count, "seatfe_element_count", "count")) return s;
    *count = m->model().num_elements();
    return SEATFE_OK;
  });
}

seatfe_status seatfe_is_seating(const seatfe_model* model, int* is_seating) {
  return guarded("seatfe_is_seating", [&] {
    Use m(model, "seatfe_is_seating", Use::WhileRunning);
    if (m.status()) return m.status();
    if (auto s = need(is_seating, "seatfe_is_seating", "is_seating")) return s;
    *is_seating = m->seating ? 1 : 0;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_node_ids(const seatfe_model* model, long long* ids, size_t capacity,
                              size_t* needed) {
  return guarded("seatfe_node_ids", [&] {
    Use m(model, "seatfe_node_ids", Use::WhileRunning);
    if (m.status()) return m.status();
    const auto& nid = m->model().node_ids;
    std::vector<long long> v(nid.begin(), nid.end());
    return capi::copy_out(v.data(), v.size(), ids, capacity, needed, "seatfe_node_ids");
  });
}

seatfe_status seatfe_set_solver(seatfe_model* model, seatfe_solver solver) {
  return guarded("seatfe_set_solver", [&] {
    Use m(model, "seatfe_set_solver");
    if (m.status()) return m.status();
    if (solver != SEATFE_SOLVER_DEFAULT && solver != SEATFE_SOLVER_EXPLICIT &&
        solver != SEATFE_SOLVER_QUASI_STATIC && solver != SEATFE_SOLVER_IMPLICIT_ONLY)
      return fail(SEATFE_ERROR_INVALID_ARGUMENT,
                  "seatfe_set_solver: unknown solver " + std::to_string(static_cast<int>(solver)) +
                      " (SEATFE_SOLVER_DEFAULT, _EXPLICIT, _QUASI_STATIC or _IMPLICIT_ONLY)");
    m->solver = solver;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_set_end_time(seatfe_model* model, double end_time) {
  return guarded("seatfe_set_end_time", [&] {
    Use m(model, "seatfe_set_end_time");
    if (m.status()) return m.status();
    if (!(end_time > 0.0) || !std::isfinite(end_time))
      return fail(SEATFE_ERROR_INVALID_ARGUMENT, "seatfe_set_end_time: the end time must be > 0 s");
    Controls& c = m->model().controls;
    c.end_time = end_time;
    if (m->seating) c.output_interval = end_time / 10.0;  // ST-2's ten states
    return SEATFE_OK;
  });
}

seatfe_status seatfe_set_threads(seatfe_model* model, int threads) {
  return guarded("seatfe_set_threads", [&] {
    Use m(model, "seatfe_set_threads");
    if (m.status()) return m.status();
    if (threads < 0)
      return fail(SEATFE_ERROR_INVALID_ARGUMENT,
                  "seatfe_set_threads: threads must be >= 0 (0: all cores)");
    m->threads = threads;
    return SEATFE_OK;
  });
}

seatfe_status seatfe_cancel(seatfe_model* model) {
  return guarded("seatfe_cancel", [&] {
    Use m(model, "seatfe_cancel", Use::WhileRunning);
    if (m.status()) return m.status();
    m->cancel.store(true);
    return SEATFE_OK;
  });
}

seatfe_status seatfe_run(seatfe_model* model, seatfe_progress_fn callback, void* user_data) {
  return guarded("seatfe_run", [&] {
    Use m(model, "seatfe_run", Use::StartRun);
    if (m.status()) return m.status();
    struct ConsumeCancel {  // a cancel request ends with the run it stopped
      std::atomic<bool>& c;
      ~ConsumeCancel() { c.store(false); }
    } consume{m->cancel};
    m->have_results = false;
    m->frame.reset();
    capi::CallbackObserver obs(callback, user_data, m->cancel);
    const seatfe_solver how = m->solver == SEATFE_SOLVER_DEFAULT ? m->default_solver : m->solver;
    const bool qs = how != SEATFE_SOLVER_EXPLICIT;
    if (m->seating) {  // the study's pipeline, as `seatfe run` (study/seating_run.hpp, ST-2)
      const auto method = how == SEATFE_SOLVER_IMPLICIT_ONLY ? study::StudyMethod::LoadPath
                          : qs ? study::StudyMethod::SettleThenEquilibrium
                               : study::StudyMethod::SettleOnly;
      // the load path runs on a copy: the model itself stays explicit
      study::SeatingModel load_path_copy;
      study::SeatingModel* target = m->seating.get();
      if (method == study::StudyMethod::LoadPath) {
        load_path_copy = *m->seating;
        target = &load_path_copy;
      }
      study::StudyHooks hooks;
      hooks.settle = [&](const solve::ExplicitSolver&) -> solve::Observer* { return &obs; };
      hooks.load_path = [&](const solve::QuasiStaticSolver&) -> solve::Observer* { return &obs; };
      hooks.equilibrium = &obs;
      const study::StudyRun run = study::run_seating_study(*target, method, hooks, m->threads);
      m->result = run.settle;
      if (method == study::StudyMethod::LoadPath) {
        capi::keep_results(*m, target->model, *run.static_solver, target);
      } else if (run.equilibrium_ran && run.equilibrium.ok) {
        capi::keep_results(*m, target->model, *run.static_solver, target);
        m->result.cycles += run.equilibrium.cycles;
      } else {
        capi::keep_results(*m, target->model, *run.settle_solver, target);
        if (run.equilibrium_ran) {  // the settled state is kept, the run reports the failure
          m->result.ok = false;
          m->result.cancelled = run.equilibrium.cancelled;
          m->result.error = "the static equilibrium from the settled state failed (" +
                            run.equilibrium.error + "); the settled state is kept";
        }
      }
    } else {
      Model& deck = m->deck;
      if (qs) {
        solve::QuasiStaticOptions o;
        o.threads = m->threads;
        o.initial_steps = solve::initial_steps_of(deck);
        capi::run_with<solve::QuasiStaticSolver>(*m, deck, o, obs, nullptr);
      } else {
        solve::ExplicitOptions o;
        o.threads = m->threads;
        o.max_cycles = deck.controls.end_cycles;
        capi::run_with<solve::ExplicitSolver>(*m, deck, o, obs, nullptr);
      }
    }
    if (m->result.ok) return SEATFE_OK;
    if (m->result.cancelled) return fail(SEATFE_ERROR_CANCELLED, "seatfe_run: " + m->result.error);
    return fail(SEATFE_ERROR_SOLVER,
                "seatfe_run: " + m->result.error + " (the last good state is kept)");
  });
}

}  // extern "C"
