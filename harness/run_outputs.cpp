#include "run_outputs.hpp"

#include <cmath>
#include <cstdio>

#include "lcm_publisher.hpp"
#include "seatfe/measure/support_forces.hpp"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "state_sink.hpp"

namespace seatfe::cli {

namespace {

/// The state sink plus a line per output state with the support sums: how far the body is
/// from equilibrium while it settles (ST-2).
template <class Solver>
class SettleSink : public Sink<Solver> {
 public:
  SettleSink(const study::SeatingModel& s, const Solver& solver, const std::string& out,
             const std::string& name, bool vtu, TerminalProgress& tp)
      : Sink<Solver>(s.model, solver, out, name, vtu, tp), s_(s), solver_(solver) {}
  void output(const solve::StateView& sv) override {
    Sink<Solver>::output(sv);
    if (const auto* cs = solver_.contact()) {
      const auto f = measure::seat_forces(cs->results(), s_.links, s_.seat.tilts(), s_.weight_n);
      std::printf("  t %.3f s: Fz SP %.1f SB %.1f FS %.1f N; Sum_Fx %.1f, Sum_Fz %.1f N\n", sv.time,
                  f.sp.global.z(), f.sb.global.z(), f.fs.global.z(), f.sum_fx, f.sum_fz);
      std::fflush(stdout);
    }
  }

 private:
  const study::SeatingModel& s_;
  const Solver& solver_;
};

/// The Newton phase's observer: the live stream follows its iterations (their residual) when
/// publishing; the terminal takes the solver's diagnostics (--log).
struct NewtonStatus : solve::Observer {
  LcmPublisher* pub;
  TerminalProgress& tp;
  NewtonStatus(LcmPublisher* p, TerminalProgress& t) : pub(p), tp(t) {}
  void progress(const solve::Progress& p) override {
    if (pub) pub->progress(p);
  }
  solve::LogLevel log_level() const override { return tp.log_level(); }
  void log(solve::LogLevel l, const std::string& line) override { tp.log(l, line); }
};

}  // namespace

/// The observers made as the phases start (they read their solver).
struct RunOutputs::Phases {
  std::unique_ptr<SettleSink<solve::ExplicitSolver>> settle;
  std::unique_ptr<SettleSink<solve::QuasiStaticSolver>> load_path;
  std::unique_ptr<TeeObserver> tee;
  std::unique_ptr<NewtonStatus> newton;

  /// the sink alone, or the sink and the publisher (the supports' forces from `solver`)
  template <class Solver>
  solve::Observer* with(solve::Observer& sink, const Solver& solver, LcmPublisher* pub,
                        const study::SeatingModel& s) {
    if (!pub) return &sink;
    pub->set_seat_forces([&s, &solver] {
      return measure::seat_forces(solver.contact()->results(), s.links, s.seat.tilts(), s.weight_n);
    });
    tee = std::make_unique<TeeObserver>(std::vector<solve::Observer*>{&sink, pub});
    return tee.get();
  }
};

RunOutputs::RunOutputs(const study::SeatingModel& s, RunOutputOptions o, TerminalProgress& tp)
    : s_(s), o_(std::move(o)), tp_(tp), phases_(std::make_unique<Phases>()) {
  if (!o_.lcm_url.empty() || !o_.lcm_log.empty())
    pub_ = std::make_unique<LcmPublisher>(o_.lcm_url, o_.name, o_.trial, o_.lcm_rate,
                                          s.model.controls.end_time, nullptr, o_.lcm_log);
  phases_->newton = std::make_unique<NewtonStatus>(pub_.get(), tp_);
}

RunOutputs::~RunOutputs() = default;

void RunOutputs::finish(const solve::RunResult& r) {
  if (pub_)
    pub_->finish(solve::Progress{o_.quasi_static ? "quasi-static" : "transient", r.time,
                                 s_.model.controls.end_time, r.cycles, r.dt, r.energy, 0.0},
                 r.ok);
}

void RunOutputs::finish_load_path(const solve::RunResult& r) { finish(r); }

study::StudyHooks RunOutputs::hooks() {
  study::StudyHooks h;
  h.settle = [this](const solve::ExplicitSolver& ex) -> solve::Observer* {
    const double body = s_.body.mass_kg, added = ex.added_mass() * 1e3;
    std::printf(
        "  explicit: step %.3g s, mass added by scaling %.3f kg (%.1f %% of the body's, "
        "seat included), mass damping %.1f /s on the scaled mass\n",
        ex.stable_dt() * s_.model.controls.tssfac, added, 100.0 * added / body,
        s_.model.controls.damping * std::sqrt(body / (body + added)));
    phases_->settle =
        std::make_unique<SettleSink<solve::ExplicitSolver>>(s_, ex, o_.out, o_.name, o_.vtu, tp_);
    phases_->settle->set_encoding(o_.vtu_encoding);
    return phases_->with(*phases_->settle, ex, pub_.get(), s_);
  };
  h.settled = [this](const solve::ExplicitSolver& ex, const solve::RunResult& r) {
    finish(r);
    tp_.finish();
    // nodes still sliding at the end: the body creeps there, held by damping (study.md ST-2)
    const std::string sliding = ex.contact()->sliding_summary();
    std::printf("  friction at the end: %s\n",
                sliding.empty() ? "no contact node sliding" : sliding.c_str());
    if (o_.equilibrium && r.ok) {
      std::printf("  static equilibrium (KINSOL) from the settled state at t %.3f s ...\n", r.time);
      std::fflush(stdout);
    }
  };
  h.load_path = [this](const solve::QuasiStaticSolver& q) -> solve::Observer* {
    phases_->load_path =
        std::make_unique<SettleSink<solve::QuasiStaticSolver>>(s_, q, o_.out, o_.name, o_.vtu, tp_);
    phases_->load_path->set_encoding(o_.vtu_encoding);
    return phases_->with(*phases_->load_path, q, pub_.get(), s_);
  };
  h.equilibrium = phases_->newton.get();
  return h;
}

}  // namespace seatfe::cli
