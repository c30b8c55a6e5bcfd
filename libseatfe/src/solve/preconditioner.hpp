#pragma once
// The quasi-static solver's preconditioner (docs/theory/quasi_static.md QS-3): the tangent's
// pattern padded once for every later tangent, CHOLMOD's supernodal LL^T with the shift
// ladder for an indefinite tangent (K + s |diag K|), the LDL^T where no shift may be used,
// the factor in float with refinement, smoothed aggregation multigrid, and the automatic
// choice between direct and multigrid from the factor's predicted size. It knows matrices,
// not physics.
#include <omp.h>

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "float_supernodal_cholesky.hpp"
#include "seatfe/solve/log.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "smoothed_aggregation.hpp"
#include "supernodal_substitution.hpp"

namespace seatfe::solve::detail {

using SpMat = Eigen::SparseMatrix<double>;

/// Debian's CHOLMOD runs its supernodal scatter loops on a fixed 4 OpenMP threads
/// (CHOLMOD_OMP_NUM_THREADS), more than this machine's cores beside OpenBLAS's own threads:
/// no parallel region is active while the guard lives (measured on the peer block: a
/// factorisation 0.46-0.69 s with them, 0.27-0.40 s without; quasi_static.md QS-3)
class SerialOpenMP {
 public:
  SerialOpenMP() : levels_(omp_get_max_active_levels()) { omp_set_max_active_levels(0); }
  ~SerialOpenMP() { omp_set_max_active_levels(levels_); }
  SerialOpenMP(const SerialOpenMP&) = delete;
  SerialOpenMP& operator=(const SerialOpenMP&) = delete;

 private:
  int levels_;
};

/// CHOLMOD's supernodal LL^T with its factor's arrays in view (for the supernodal substitutions)
class SupernodalLLT : public Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> {
 public:
  /// the fill-reducing permutation: column k of the factor is equation perm()[k]
  const int* perm() const { return static_cast<const int*>(m_cholmodFactor->Perm); }
  /// the column where the last factorisation met a non-positive pivot (n when it did not)
  long minor() const { return m_cholmodFactor ? static_cast<long>(m_cholmodFactor->minor) : -1; }
  /// the analysis's supernodes and rows (no values); nsuper 0 when it is not a supernodal one
  /// with int indices
  SupernodalView symbolic() const {
    SupernodalView v;
    const cholmod_factor* L = m_cholmodFactor;
    if (!L || !L->is_super || L->itype != CHOLMOD_INT) return v;
    v.n = static_cast<int>(L->n);
    v.nsuper = static_cast<int>(L->nsuper);
    v.perm = static_cast<const int*>(L->Perm);
    v.super = static_cast<const int*>(L->super);
    v.pi = static_cast<const int*>(L->pi);
    v.px = static_cast<const int*>(L->px);
    v.rows = static_cast<const int*>(L->s);
    return v;
  }
  /// the factor as arrays; nsuper 0 when it is not a supernodal LL^T of doubles with int indices
  SupernodalView view() const {
    SupernodalView v;
    const cholmod_factor* L = m_cholmodFactor;
    if (!L || !L->is_ll || L->xtype != CHOLMOD_REAL || L->dtype != CHOLMOD_DOUBLE ||
        L->minor < L->n)
      return v;
    v = symbolic();
    v.x = static_cast<const double*>(L->x);
    return v;
  }
};

/// The preconditioner: a factorisation of the tangent (direct) or a smoothed-aggregation
/// multigrid V-cycle (iterative, QS-3g). The Krylov solver (GMRES) works on the exact tangent, so a
/// stale or approximate factorisation still gives the exact Newton step
/// (docs/theory/quasi_static.md, QS-3).
inline const Log kNoLog;  // before a run sets the solver's

class Preconditioner {
 public:
  Preconditioner(LinearSolverKind k, bool single, bool float_factor)
      : kind_(k), single_(single), float_factor_(float_factor) {}
  /// Where its diagnostics go (the solver's log, set for each run).
  void set_log(const Log* log) { log_ = log; }
  double t_factor = 0, t_solve = 0, t_analyse = 0;
  long n_factor = 0, n_solve = 0, n_analyse = 0, n_lumped = 0, n_shifted = 0, n_ldlt = 0;
  long n_gave_up = 0;  // factorisations given up at max_shift (their tries counted as one)
  long n_float = 0, n_refine = 0;  // factorisations in float (QS-3f); refinement sweeps
  /// `shift`: an indefinite tangent may be factorised shifted (regularised problems only: an
  /// unregularised singular one must reach the LDL^T, whose answer shows the free mode);
  /// `max_shift`: where that shift would not do, no factor and gave_up() (the caller
  /// factorises another tangent)
  bool factor(const SpMat& K_in, bool shift, double max_shift = 100.0) {
    gave_up_ = false;
    ScopedTimer timer(t_factor);
    ++n_factor;
    if (kind_ == LinearSolverKind::Iterative) return factor_multigrid(K_in);
    const SerialOpenMP serial;
    SpMat Kc;  // pad() reads a compressed matrix
    if (!K_in.isCompressed()) Kc = K_in, Kc.makeCompressed();
    update_pattern(K_in.isCompressed() ? K_in : Kc);
    // an indefinite tangent: the supernodal Cholesky of K + s |diag K| for s = 1e-6, 1e-4,
    // 1e-2, 1, 100 (the last two turn negative diagonals positive): GMRES on the exact tangent
    // takes a shifted factor as preconditioner (QS-3b); the simplicial LDL^T only when even
    // that fails (on the default seated body one LDL^T factorisation took a minute against
    // 1 s for the supernodal one). Once a tangent of the run needed a shift, the next ones
    // start at the smallest: one that turned indefinite in a soft global mode fails at the
    // last supernodes, so the unshifted try costs a whole factorisation (peer block 48 x 48 x
    // 24: 46 s); starting higher, at the last shift, left the 38 x 38 x 19 mesh's last step
    // stalled (its predictor, the shifted factor's solve, off in the soft mode; QS-3b)
    shifted_ = false;
    double sh = shift && needed_shift_ ? 1e-6 : 0.0;
    bool definite = false;
    in_float_ = false;
    for (;;) {
      definite = try_factor(sh, shift);
      if (definite || !shift || sh >= 100.0) break;
      if (sh >= 0.5 * max_shift) {  // (100 * 1e-6 rounds below 1e-4)
        gave_up_ = true;            // no factor now: the caller factorises another tangent
        ++n_gave_up;
        single_factor_.clear();
        double_factor_.clear();
        return false;
      }
      sh = sh == 0.0 ? 1e-6 : 100.0 * sh;
    }
    return keep_factor(sh, definite);
  }

 private:
  /// the multigrid hierarchy, in parallel (QS-3g)
  bool factor_multigrid(const SpMat& K_in) {
    // the elements' tangent alone is stored whole, the extended one (contact, bodies) as its
    // lower triangle
    bool lower = true;
    for (Eigen::Index j = 0; j < K_in.outerSize() && lower; ++j)
      for (SpMat::InnerIterator it(K_in, j); it; ++it)
        if (it.row() < j) {
          lower = false;
          break;
        }
    if (lower) amg_full_ = K_in.selfadjointView<Eigen::Lower>();
    const SpMat& K = lower ? amg_full_ : K_in;
    const bool ok = amg_.setup(K);
    amg_K_ = ok ? &K : nullptr;  // for the exact solve that may follow
    (*log_)(LogLevel::Debug, "multigrid: %d levels, operator complexity %.2f%s%s", amg_.levels(),
            amg_.operator_complexity(), ok ? "" : "; ", amg_.error().c_str());
    return ok;
  }

  /// contact couples new pairs of nodes as slave nodes move between master facets (QS-3b):
  /// the analysed pattern is the union of the tangents' patterns since the last analysis; a
  /// tangent inside it is factorised with that analysis, its missing entries zero; the few
  /// entries of a tangent outside it are moved onto the diagonal (|k_ij| onto k_jj: the
  /// matrix changes by a positive semi-definite one, so an SPD tangent stays SPD), and GMRES
  /// on the exact tangent makes up the difference; a new analysis (METIS ordering) when more
  /// than a hundredth of the entries are outside, from that tangent's pattern once the union
  /// has grown by a fifth
  void update_pattern(const SpMat& K) {
    const long outside = pad(K);
    n_lumped += outside > 0 ? outside : 0;
    if (outside < 0 || outside > K.nonZeros() / 100) {
      if (padded_.rows() == K.rows() && padded_.nonZeros() <= K.nonZeros() * 6 / 5) {
        SpMat a = padded_, b = K;
        std::fill(a.valuePtr(), a.valuePtr() + a.nonZeros(), 1.0);
        std::fill(b.valuePtr(), b.valuePtr() + b.nonZeros(), 1.0);
        padded_ = a + b;  // positive entries: the sum drops none
      } else {
        padded_ = K;
      }
      padded_.makeCompressed();
      pad(K);
      analyse();
    }
  }

  /// one factorisation of the padded tangent shifted by sh |diag K| (0: none): in float where
  /// analysed (QS-3f), CHOLMOD's double factorisation where float's pivots fail at the last try
  /// (a tangent positive definite in double but not in float's rounding); true when definite
  bool try_factor(double sh, bool shift) {
    const auto t_try = std::chrono::steady_clock::now();
    bool definite = false;
    shifted_ = sh > 0.0;
    long minor = -1;
    in_float_ = float_chol_.analysed();
    if (in_float_) {
      minor = float_chol_.factorize(padded_.valuePtr(), sh);
      definite = minor == padded_.rows();
      if (!definite && (!shift || sh >= 100.0)) in_float_ = false;
    }
    if (!in_float_) {
      if (sh == 0.0) {
        llt_.factorize(padded_);
      } else {
        SpMat S = padded_;
        for (Eigen::Index j = 0; j < S.outerSize(); ++j)
          for (SpMat::InnerIterator it(S, j); it; ++it)
            if (it.row() == j) it.valueRef() += sh * std::abs(it.value());
        llt_.factorize(S);
      }
      definite = llt_.info() == Eigen::Success;
      minor = llt_.minor();
    }
    (*log_)(LogLevel::Debug,  // with the equation
            "factor: shift %g %s in %s (failed at column %ld of %ld, equation %d), %.2f s", sh,
            definite ? "definite" : "indefinite", in_float_ ? "float" : "double",
            definite ? -1L : minor, static_cast<long>(padded_.rows()),
            definite ? -1 : llt_.perm()[minor],
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t_try).count());
    return definite;
  }

  /// the factor kept for the solves after the shift ladder ended at sh: the supernodal one (in
  /// float or double), or the simplicial LDL^T where still indefinite
  bool keep_factor(double sh, bool definite) {
    n_shifted += shifted_ ? 1 : 0;
    needed_shift_ = needed_shift_ || (shifted_ && definite);
    shift_ = sh;
    had_definite_ = had_definite_ || (!shifted_ && definite);
    use_ldlt_ = !definite;  // still indefinite: LDL^T instead
    single_factor_.clear();
    double_factor_.clear();
    n_float += in_float_ && definite ? 1 : 0;
    if (in_float_ && definite) {
      single_factor_.assign(float_chol_.view());
    } else if (!use_ldlt_) {  // the substitutions by supernodes, on threads (QS-3c, QS-3e)
      const SupernodalView v = llt_.view();
      // its values in float where asked (the default; its exact solves are CHOLMOD's), else
      // the double factor where it lies
      if (v.nsuper > 0 && single_) single_factor_.assign(v);
      if (v.nsuper > 0 && !single_) double_factor_.assign(v);
    }
    if (use_ldlt_) {
      ++n_ldlt;
      if (!ldlt_analysed_) ldlt_.analyzePattern(padded_);
      ldlt_analysed_ = true;
      ldlt_.factorize(padded_);
    }
    return use_ldlt_ ? ldlt_.info() == Eigen::Success : true;
  }

 public:
  /// Automatic (QS-3h): CHOLMOD's analysis of K's pattern (kept for the first factor() when
  /// the direct solver is chosen) predicts the factorisation's flops and the factor's values;
  /// past either limit the multigrid instead (docs/theory/quasi_static.md QS-3h: the
  /// factorisation's flops grow as unknowns^2, the multigrid's work as the unknowns). Returns
  /// the reason, for the report.
  /// `by_flops`: the flops limit applies (models without contact or rigid bodies, the kind
  /// it was measured on); the memory limit always does
  std::string choose(const SpMat& K, double flops_per_equation, double memory_fraction,
                     bool by_flops) {
    if (kind_ != LinearSolverKind::Automatic) return "";
    padded_ = K;
    padded_.makeCompressed();
    analyse();
    const auto& c = llt_.cholmod();
    const double n = std::max<double>(1.0, static_cast<double>(K.rows()));
    // the factor's values in double, and their float copy that the substitutions read (QS-3c)
    const double bytes = c.lnz * (single_ ? 12.0 : 8.0);
    const double memory =
        static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
    const bool too_slow = by_flops && c.fl > flops_per_equation * n;
    const bool too_big = memory > 0.0 && bytes > memory_fraction * memory;
    kind_ = too_slow || too_big ? LinearSolverKind::Iterative : LinearSolverKind::Direct;
    if (kind_ == LinearSolverKind::Iterative) padded_ = SpMat();  // no analysis kept
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.3g", flops_per_equation);
    char text[400];
    std::snprintf(text, sizeof text,
                  "%s: the factor %.3g values (%.3g GB, %.0f %% of the memory), %.3g flop per "
                  "equation (limits %.0f %%, %s)",
                  linear_solver_name(kind_), c.lnz, bytes / 1e9,
                  memory > 0.0 ? 100.0 * bytes / memory : 0.0, c.fl / n, 100.0 * memory_fraction,
                  by_flops ? limit : "none with contact or rigid bodies");
    return text;
  }
  /// Direct or Iterative (Automatic once choose() has run)
  LinearSolverKind kind() const { return kind_; }
  /// the last factor() stopped at its largest shift, the tangent not factorised
  bool gave_up() const { return gave_up_; }
  /// a tangent of this run was positive definite, unshifted
  bool had_definite() const { return had_definite_; }
  /// the equations' nodes and the nodes' positions, for the multigrid's aggregates and near
  /// null space (QS-3g); node -1 for a rigid body's equation, its component 0-5
  void set_nodes(std::vector<int> node, std::vector<int> component, std::vector<double> xyz) {
    amg_.set_nodes(std::move(node), std::move(component), std::move(xyz));
  }
  /// the last factorised tangent was not positive definite (LDL^T was used)
  bool indefinite() const { return use_ldlt_ || shifted_; }
  /// the shift s of the factor in use (K + s |diag K|; 0: none)
  double shift() const { return shifted_ ? shift_ : 0.0; }
  /// solves one factorisation costs, from CHOLMOD's counts (flops of the factorisation over
  /// the 4 nnz(L) of a forward and back substitution); 0 when unknown (not the supernodal LLT)
  double solves_per_factor() const {
    return use_ldlt_ || kind_ == LinearSolverKind::Iterative ? 0.0 : solves_per_factor_;
  }
  /// v <- K^-1 v by the factor; `exact`: by the double factor even where the substitutions
  /// read its values rounded to float, or refined in double after a float factorisation (the
  /// linear predictor's step is taken as it comes, no GMRES behind it)
  void solve(Eigen::Map<Eigen::VectorXd> v, bool exact = false) {
    if (exact && in_float_ && single_factor_.valid()) {
      refine(v);
      return;
    }
    if (kind_ == LinearSolverKind::Iterative) {
      if (exact && amg_K_)
        conjugate_gradients(v);
      else
        v_cycle(v.data());
      return;
    }
    ++n_solve;
    ScopedTimer timer(t_solve);
    if (!use_ldlt_) {  // on their own threads (QS-3e)
      if (single_factor_.valid() && !exact) {
        single_factor_.solve(v.data());
        return;
      }
      if (double_factor_.valid()) {
        double_factor_.solve(v.data());
        return;
      }
    }
    const SerialOpenMP serial;
    // one right-hand side: memory-bound triangular solves, whose BLAS threads only wake to
    // compete with this process's own (QS-3d)
    const ScopedBlasThreads blas(1);
    if (use_ldlt_)
      v = ldlt_.solve(Eigen::VectorXd(v));
    else
      v = llt_.solve(Eigen::VectorXd(v));
  }

 private:
  /// v <- K^-1 v by conjugate gradients on the tangent given to the last factor(), each
  /// iteration preconditioned by a V-cycle, to 1e-8 of v (the linear predictor's step,
  /// QS-3g); stops at a non-positive curvature (an indefinite tangent) with what it has
  void conjugate_gradients(Eigen::Map<Eigen::VectorXd> v) {
    const SpMat& K = *amg_K_;
    const Eigen::Index n = v.size();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n), r = v, z = r, Kp(n);
    v_cycle(z.data());
    Eigen::VectorXd p = z;
    double rz = r.dot(z);
    const double r0 = r.norm();
    for (int it = 0; it < 1000 && r.norm() > 1e-8 * r0; ++it) {
      Kp.noalias() = K * p;  // both triangles stored
      const double pKp = p.dot(Kp);
      if (!(pKp > 0.0)) break;
      const double a = rz / pKp;
      x += a * p;
      r -= a * Kp;
      z = r;
      v_cycle(z.data());
      const double rz1 = r.dot(z);
      p = z + (rz1 / rz) * p;
      rz = rz1;
    }
    v = x;
  }
  /// w <- M^-1 w by one V-cycle of the multigrid, counted and timed as a solve (QS-3g)
  void v_cycle(double* w) {
    ++n_solve;
    ScopedTimer timer(t_solve);
    amg_.apply(w);
  }
  /// v <- S^-1 v for the factorised S = K + s |diag K| by the float factor and iterative
  /// refinement in double (QS-3f): x += M^-1 (v - S x) until the residual is 1e-10 of v's
  /// (each sweep cuts it by the float factor's error), 12 sweeps at most
  void refine(Eigen::Map<Eigen::VectorXd> v) {
    const Eigen::VectorXd b = v;
    Eigen::VectorXd x = b, r(b.size());
    solve(Eigen::Map<Eigen::VectorXd>(x.data(), x.size()));
    const double bn = b.norm();
    Eigen::VectorXd d = padded_.diagonal().cwiseAbs() * (shifted_ ? shift_ : 0.0);
    for (int it = 0; it < 12; ++it) {
      r = b - padded_ * x - d.cwiseProduct(x);
      ++n_refine;
      if (r.norm() <= 1e-10 * bn) break;
      solve(Eigen::Map<Eigen::VectorXd>(r.data(), r.size()));
      x += r;
    }
    v = x;
  }
  /// CHOLMOD's symbolic analysis (METIS ordering, supernodes) of padded_'s pattern, and the
  /// float factorisation's where asked (QS-3f)
  void analyse() {
    ScopedTimer analysis(t_analyse);
    ++n_analyse;
    llt_.cholmod().print = 0;  // an indefinite tangent is handled in factor(), not reported
    llt_.analyzePattern(padded_);
    ldlt_analysed_ = false;
    float_chol_.clear();
    if (float_factor_) {
      const SupernodalView sym = llt_.symbolic();
      if (sym.nsuper > 0)
        float_chol_.analyse(sym, padded_.outerIndexPtr(), padded_.innerIndexPtr());
    }
    const auto& c = llt_.cholmod();
    solves_per_factor_ = c.lnz > 0.0 ? c.fl / (4.0 * c.lnz) : 0.0;
    (*log_)(LogLevel::Stats,  // the factor's size and cost, for tuning
            "cholmod: %ld equations, %ld nonzeros, factor %.0f nonzeros, %.3g flop",
            static_cast<long>(padded_.rows()), static_cast<long>(padded_.nonZeros()), c.lnz, c.fl);
  }
  LinearSolverKind kind_;
  const Log* log_ = &kNoLog;
  bool single_, float_factor_, in_float_ = false;
  FloatSupernodalCholesky float_chol_;
  FloatSubstitution single_factor_;
  DoubleSubstitution double_factor_;  // reads llt_'s factor
  /// K's values into the analysed pattern padded_ (its other entries zero), an entry outside
  /// it moved onto its column's diagonal as its magnitude; returns how many were moved, -1
  /// when K has another size or a diagonal outside the pattern. Both patterns sorted
  /// (compressed Eigen matrices).
  long pad(const SpMat& K) {
    if (padded_.rows() != K.rows() || padded_.cols() != K.cols()) return -1;
    double* pv = padded_.valuePtr();
    const int* pi = padded_.innerIndexPtr();
    const int* po = padded_.outerIndexPtr();
    long outside = 0;
    for (Eigen::Index j = 0; j < K.outerSize(); ++j) {
      int q = po[j], diag = -1;
      const int qe = po[j + 1];
      double lumped = 0.0;
      for (int k = K.outerIndexPtr()[j]; k < K.outerIndexPtr()[j + 1]; ++k) {
        const int row = K.innerIndexPtr()[k];
        while (q < qe && pi[q] < row) {
          if (pi[q] == j) diag = q;
          pv[q++] = 0.0;
        }
        if (q == qe || pi[q] != row) {
          if (row == j) return -1;
          lumped += std::abs(K.valuePtr()[k]);
          ++outside;
          continue;
        }
        if (row == j) diag = q;
        pv[q++] = K.valuePtr()[k];
      }
      for (; q < qe; ++q) {
        if (pi[q] == j) diag = q;
        pv[q] = 0.0;
      }
      if (lumped > 0.0) {
        if (diag < 0) return -1;
        pv[diag] += lumped;
      }
    }
    return outside;
  }
  bool ldlt_analysed_ = false, use_ldlt_ = false, shifted_ = false, had_definite_ = false;
  SpMat padded_;  // the analysed pattern, holding the last tangent's values
  double solves_per_factor_ = 0.0;
  bool gave_up_ = false;
  bool needed_shift_ = false;  // a tangent of the run was factorised shifted
  double shift_ = 0.0;         // the last factorisation's shift
  SupernodalLLT llt_;
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower> ldlt_;
  SmoothedAggregation amg_;
  const SpMat* amg_K_ = nullptr;
  SpMat amg_full_;  // the tangent whole, where it came as its lower triangle
};

}  // namespace seatfe::solve::detail
