#include "seatfe/solve/explicit_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "../element/solid_kernel.hpp"
#include "seatfe/core/error.hpp"

namespace seatfe::solve {

namespace {
constexpr int kFree = -1, kFixed = -2;
}

struct ExplicitSolver::Impl {
  const Model& model;
  ExplicitOptions opt;
  std::vector<element::SolidBlock> blocks;
  std::vector<std::vector<double>> hist, hist_new;
  std::vector<std::vector<double>> fe;   // per block, element-local forces
  std::vector<int> node_ptr;             // CSR node -> slots
  std::vector<std::pair<int, int>> slot;  // (block, element-local slot index: e * npe + a)
  std::vector<double> X, u, v, a, fint, fext, mass, u_prev, v_prev;
  std::vector<int> dof_kind;  // kFree, kFixed, or index into model.motions
  std::map<Id, const Curve*> curves;
  std::size_t nn = 0;

  Impl(const Model& m, ExplicitOptions o) : model(m), opt(o) {
    model.validate();
    nn = model.num_nodes();
    for (const auto& c : model.curves) curves[c.id] = &c;
    X.resize(3 * nn);
    for (std::size_t i = 0; i < nn; ++i)
      for (int k = 0; k < 3; ++k) X[3 * i + k] = model.coords[i][k];
    for (const auto& eb : model.blocks) blocks.push_back(element::SolidBlock::build(eb, model));
    mass.assign(nn, 0.0);
    std::vector<int> count(nn + 1, 0);
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const auto& b = blocks[k];
      hist.emplace_back(b.size() * b.ngp, 0.0);
      fe.emplace_back(b.size() * b.npe * 3, 0.0);
      for (std::size_t e = 0; e < b.size(); ++e)
        for (int q = 0; q < b.npe; ++q) {
          const int n = b.conn[e * b.npe + q];
          mass[n] += b.density * b.volume[e] / b.npe;  // row-sum lumping (explicit.md, EX-1)
          ++count[n + 1];
        }
    }
    hist_new = hist;
    node_ptr.assign(nn + 1, 0);
    for (std::size_t i = 0; i < nn; ++i) node_ptr[i + 1] = node_ptr[i] + count[i + 1];
    slot.resize(node_ptr[nn]);
    std::vector<int> fill(node_ptr.begin(), node_ptr.end() - 1);
    for (std::size_t k = 0; k < blocks.size(); ++k)  // fixed order: deterministic sums
      for (std::size_t e = 0; e < blocks[k].size(); ++e)
        for (int q = 0; q < blocks[k].npe; ++q) {
          const int n = blocks[k].conn[e * blocks[k].npe + q];
          slot[fill[n]++] = {static_cast<int>(k), static_cast<int>(e * blocks[k].npe + q)};
        }
    dof_kind.assign(3 * nn, kFree);
    for (std::size_t i = 0; i < nn; ++i)
      if (mass[i] == 0.0)
        for (int k = 0; k < 3; ++k) dof_kind[3 * i + k] = kFixed;  // node on no element
    for (const auto& s : model.spcs)
      for (int n : s.nodes)
        for (int k = 0; k < 3; ++k)
          if (s.dof[k]) dof_kind[3 * n + k] = kFixed;
    for (std::size_t q = 0; q < model.motions.size(); ++q)
      for (int n : model.motions[q].nodes)
        dof_kind[3 * n + model.motions[q].dof - 1] = static_cast<int>(q);
    u.assign(3 * nn, 0.0);
    v = a = fint = fext = u_prev = v_prev = u;
  }

  double curve(Id id, double t) const {
    if (id == 0) return 1.0;
    return (*curves.at(id))(t);
  }

  /// Internal forces at x = X + u into fint; returns false and names the element on inversion.
  bool internal_forces(const std::vector<double>& vel, bool with_history, std::string& err) {
    std::vector<double> x(3 * nn);
    for (std::size_t i = 0; i < 3 * nn; ++i) x[i] = X[i] + u[i];
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const auto& b = blocks[k];
      const long ne = static_cast<long>(b.size());
      long bad = -1;
      double badJ = 0.0;
      std::visit(
          [&](const auto& law) {
#pragma omp parallel for schedule(static)
            for (long e = 0; e < ne; ++e) {
              const double J = element::detail::force(
                  b, law, static_cast<std::size_t>(e), X.data(), x.data(), vel.data(),
                  hist[k].data(), &fe[k][static_cast<std::size_t>(e) * b.npe * 3],
                  with_history ? hist_new[k].data() : nullptr);
              if (!(J > 0.0)) {
#pragma omp critical
                if (bad < 0 || e < bad) {
                  bad = e;
                  badJ = J;
                }
              }
            }
          },
          b.law);
      if (bad >= 0) {
        std::ostringstream s;
        s << "element " << b.ids[bad] << " (part " << b.part_id << ") inverted (det F = " << badJ
          << ")";
        err = s.str();
        return false;
      }
    }
    const long n = static_cast<long>(nn);
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
      double f[3] = {0, 0, 0};
      for (int s = node_ptr[i]; s < node_ptr[i + 1]; ++s) {
        const double* p = &fe[slot[s].first][3 * static_cast<std::size_t>(slot[s].second)];
        f[0] += p[0];
        f[1] += p[1];
        f[2] += p[2];
      }
      for (int k = 0; k < 3; ++k) fint[3 * i + k] = f[k];
    }
    return true;
  }

  /// f_ext = -m a_base for body loads (explicit.md, EX-6). `dr` evaluates curves for DR.
  void external_forces(double t, bool dr) {
    std::fill(fext.begin(), fext.end(), 0.0);
    for (const auto& l : model.body_loads) {
      double s = l.sf;
      if (l.curve_id) {
        const Curve& c = *curves.at(l.curve_id);
        s *= dr ? (c.sidr >= 1 ? c(t) : c(0.0)) : (c.sidr == 1 ? c(0.0) : c(t));
      }
      for (std::size_t i = 0; i < nn; ++i) fext[3 * i + l.direction] -= mass[i] * s;
    }
    for (const auto& l : model.nodal_loads) {  // f = sf curve(t) (explicit.md, EX-6)
      double s = l.sf;
      if (l.curve_id) {
        const Curve& c = *curves.at(l.curve_id);
        s *= dr ? (c.sidr >= 1 ? c(t) : c(0.0)) : (c.sidr == 1 ? c(0.0) : c(t));
      }
      for (int n : l.nodes) fext[3 * static_cast<std::size_t>(n) + l.dof - 1] += s;
    }
  }

  double stable_dt() const {
    std::vector<double> x(3 * nn);
    for (std::size_t i = 0; i < 3 * nn; ++i) x[i] = X[i] + u[i];
    double dt = 1e300;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const auto& b = blocks[k];
      const long ne = static_cast<long>(b.size());
      double bdt = 1e300;
      std::visit(
          [&](const auto& law) {
            double damp = 0.0;
            if constexpr (std::is_same_v<std::decay_t<decltype(law)>, material::FoamLaw>)
              damp = law.damp();
#pragma omp parallel for reduction(min : bdt) schedule(static)
            for (long e = 0; e < ne; ++e) {
              const double w2 = element::max_frequency_sq(b, static_cast<std::size_t>(e), x.data());
              // dt = 2 / omega_max, reduced for the foam's viscous term (EX-3, EX-4)
              bdt = std::min(bdt, 2.0 / std::sqrt(w2) / (1.0 + damp));
            }
          },
          b.law);
      dt = std::min(dt, bdt);
    }
    return dt;
  }
};

ExplicitSolver::ExplicitSolver(const Model& model, ExplicitOptions options)
    : impl_(std::make_unique<Impl>(model, options)) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  if (model.blocks.empty()) throw InputError("", "model has no elements");
}
ExplicitSolver::~ExplicitSolver() = default;

double ExplicitSolver::stable_dt() const { return impl_->stable_dt(); }
const std::vector<double>& ExplicitSolver::displacement() const { return impl_->u; }
const std::vector<double>& ExplicitSolver::velocity() const { return impl_->v; }
const std::vector<double>& ExplicitSolver::lumped_mass() const { return impl_->mass; }
const std::vector<element::SolidBlock>& ExplicitSolver::blocks() const { return impl_->blocks; }
const std::vector<double>& ExplicitSolver::history(std::size_t k) const { return impl_->hist[k]; }
const Model& ExplicitSolver::model() const { return impl_->model; }

RunResult ExplicitSolver::run(Observer* obs) {
  Impl& s = *impl_;
  const Model& m = s.model;
  const Controls& c = m.controls;
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  RunResult res;
  const std::size_t ndof = 3 * s.nn;
  std::vector<double> fint_old(ndof), fext_old(ndof), react(ndof, 0.0), react_old(ndof, 0.0);
  std::vector<double> v_new(ndof, 0.0), a_presc(ndof, 0.0);
  Energies E;
  double ke0 = 0.0;
  for (std::size_t d = 0; d < ndof; ++d) ke0 += 0.5 * s.mass[d / 3] * s.v[d] * s.v[d];
  double last_progress = -1e9;
  std::string err;

  // reactions at constrained dofs: R = f_int - f_ext + m a (explicit.md, EX-7)
  auto reactions = [&](std::vector<double>& R) {
    for (std::size_t d = 0; d < ndof; ++d)
      R[d] = s.dof_kind[d] == kFree ? 0.0 : s.fint[d] - s.fext[d] + s.mass[d / 3] * a_presc[d];
  };
  auto accelerations = [&] {
    for (std::size_t d = 0; d < ndof; ++d)
      s.a[d] = s.dof_kind[d] == kFree ? (s.fext[d] - s.fint[d]) / s.mass[d / 3] : 0.0;
  };
  auto collect_reactions = [&] {
    res.reactions.clear();
    for (const auto& spc : m.spcs) {
      SetReaction r{"spc", spc.set_id, Vec3::Zero()};
      for (int n : spc.nodes)
        for (int k = 0; k < 3; ++k)
          if (spc.dof[k]) r.force[k] += react[3 * n + k];
      res.reactions.push_back(r);
    }
    for (const auto& pm : m.motions) {
      SetReaction r{"prescribed_motion", pm.set_id, Vec3::Zero()};
      for (int n : pm.nodes) r.force[pm.dof - 1] += react[3 * n + pm.dof - 1];
      res.reactions.push_back(r);
    }
  };

  // One phase (dynamic relaxation or transient); false on a solver failure.
  auto phase = [&](const std::string& name, bool dr, double t_end) -> bool {
    double t = 0.0;
    long cyc = 0;
    const double tss = dr && c.dr_tssfac > 0 ? c.dr_tssfac : c.tssfac;
    auto new_dt = [&] {
      double d = tss * s.stable_dt();
      if (c.dt_init > 0.0 && !dr) d = std::min(d, c.dt_init);
      return d;
    };
    double dt = new_dt(), dt_prev = dt;
    double next_out = c.output_interval > 0 ? c.output_interval : 1e300;
    double ke_peak = 0.0, ke_window = 0.0, ratio = 1.0;
    double e_scale = std::max(ke0, 1e-300);  // largest energy so far: the balance's scale
    bool converged = false;
    s.external_forces(0.0, dr);
    if (!s.internal_forces(s.v, false, err)) return false;
    accelerations();
    reactions(react);
    if (obs && !dr) obs->output(StateView{t, cyc, &s.u, &s.v});
    bool first = true;
    while (true) {
      if (dr ? (converged || t >= c.dr_end_time) : t >= t_end * (1 - 1e-12)) break;
      if (s.opt.max_cycles > 0 && res.cycles + cyc >= s.opt.max_cycles) break;
      if (!dr && t + dt > t_end) dt = t_end - t;
      const double dtavg = first ? 0.5 * dt : 0.5 * (dt + dt_prev);
      const double D = dr ? 0.0 : (c.damping_curve ? c.damping * s.curve(c.damping_curve, t)
                                                   : c.damping);
      const double tn = t + dt;
      for (std::size_t d = 0; d < ndof; ++d) {
        double vn = s.v[d];
        const int kind = s.dof_kind[d];
        if (kind == kFree) {
          // v^{n+1/2} = [(1 - D dt/2) v^{n-1/2} + dt a^n] / (1 + D dt/2) (EX-5)
          vn = ((1.0 - 0.5 * D * dtavg) * vn + dtavg * s.a[d]) / (1.0 + 0.5 * D * dtavg);
          if (dr) vn *= c.dr_factor;  // DR velocity scaling (EX-8)
        } else if (kind == kFixed) {
          vn = 0.0;
        } else {
          const PrescribedMotion& pm = m.motions[static_cast<std::size_t>(kind)];
          if (tn < pm.birth || tn > pm.death) {
            vn += dtavg * (s.fext[d] - s.fint[d]) / s.mass[d / 3];
          } else if (pm.kind == PrescribedMotion::Kind::Displacement) {
            vn = (pm.sf * s.curve(pm.curve_id, tn) - s.u[d]) / dt;
          } else if (pm.kind == PrescribedMotion::Kind::Velocity) {
            vn = pm.sf * s.curve(pm.curve_id, t + 0.5 * dt);
          } else {
            vn += dtavg * pm.sf * s.curve(pm.curve_id, t);
          }
          a_presc[d] = (vn - s.v[d]) / dtavg;
        }
        v_new[d] = vn;
      }
      // kinetic energy at t^n from the mean of the half-step velocities (EX-9)
      double ke = 0.0, pdamp = 0.0;
      for (std::size_t d = 0; d < ndof; ++d) {
        const double vv = first ? s.v[d] : 0.5 * (s.v[d] + v_new[d]);
        ke += 0.5 * s.mass[d / 3] * vv * vv;
        pdamp += D * s.mass[d / 3] * v_new[d] * v_new[d];
      }
      E.kinetic = ke;
      if (!dr) {
        // balance at t^n: E_kin + E_int + E_damp - W_ext = E_kin(0) (EX-11)
        const double total = E.kinetic + E.internal + E.damping - E.external_work - ke0;
        e_scale = std::max({e_scale, std::abs(E.external_work), E.kinetic, std::abs(E.internal)});
        E.balance_error = std::abs(total) / e_scale;
      }
      if (dr) {
        ke_peak = std::max(ke_peak, ke);
        ke_window = std::max(ke_window, ke);
        if (cyc > 0 && cyc % std::max(1, c.dr_check_cycles) == 0 && ke_peak > 0.0) {
          // largest kinetic energy of the last NRCYCK cycles over its peak (EX-8): a check that
          // falls on a turning point of an oscillation cannot stop the relaxation early
          ratio = ke_window / ke_peak;
          if (ratio < c.dr_tolerance) converged = true;
          ke_window = 0.0;
        }
      }
      s.u_prev = s.u;
      s.v_prev = s.v;
      for (std::size_t d = 0; d < ndof; ++d) s.u[d] += dt * v_new[d];
      fint_old = s.fint;
      fext_old = s.fext;
      react_old = react;
      s.external_forces(tn, dr);
      if (!s.internal_forces(v_new, true, err)) {
        s.u = s.u_prev;  // keep the last good state
        s.v = s.v_prev;
        std::ostringstream o;
        o << err << " at time " << tn << " (" << name << ", cycle " << cyc + 1 << ")";
        err = o.str();
        res.time = t;
        return false;
      }
      t = tn;
      ++cyc;
      for (std::size_t k = 0; k < s.blocks.size(); ++k) s.hist[k].swap(s.hist_new[k]);
      s.v = v_new;
      accelerations();
      reactions(react);
      // incremental work, trapezoid in time (EX-10)
      double dEi = 0.0, dW = 0.0;
      for (std::size_t d = 0; d < ndof; ++d) {
        const double du = s.u[d] - s.u_prev[d];
        dEi += 0.5 * (fint_old[d] + s.fint[d]) * du;
        dW += 0.5 * (fext_old[d] + s.fext[d] + react_old[d] + react[d]) * du;
      }
      E.internal += dEi;
      E.external_work += dW;
      E.damping += pdamp * dt;
      first = false;
      dt_prev = dt;
      if (cyc % std::max(1, s.opt.dt_update_cycles) == 0) dt = new_dt();
      if (obs && wall() - last_progress >= s.opt.progress_interval_s) {
        last_progress = wall();
        obs->progress(Progress{name, t, dr ? c.dr_end_time : t_end, cyc, dt, E, ratio});
      }
      if (obs && !dr && t >= next_out * (1 - 1e-12) && t < t_end * (1 - 1e-12)) {
        next_out += c.output_interval;
        obs->output(StateView{t, cyc, &s.u, &s.v});
      }
    }
    if (dr) {
      res.dr_converged = converged;
      res.dr_cycles = cyc;
      std::fill(s.v.begin(), s.v.end(), 0.0);
      if (obs && c.end_time <= 0.0) obs->output(StateView{t, cyc, &s.u, &s.v});
    }
    res.time = t;
    res.cycles += cyc;
    res.dt = dt;
    res.energy = E;
    collect_reactions();
    if (obs) {
      obs->progress(Progress{name, t, dr ? t : t_end, cyc, dt, E, ratio});
      if (!dr) obs->output(StateView{t, cyc, &s.u, &s.v});
    }
    return true;
  };

  bool ok = true;
  if (c.dynamic_relaxation) ok = phase("dynamic relaxation", true, 0.0);
  if (ok && c.end_time > 0.0) {
    if (c.dynamic_relaxation) {  // transient starts from the relaxed state at rest
      E = Energies{};
      ke0 = 0.0;
      std::fill(a_presc.begin(), a_presc.end(), 0.0);
    }
    ok = phase("transient", false, c.end_time);
  }
  if (!ok) {
    res.ok = false;
    res.error = err;
    res.energy = E;
    collect_reactions();
  }
  res.wall_s = wall();
  return res;
}

}  // namespace seatfe::solve
