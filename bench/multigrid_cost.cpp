// bench_multigrid: the library's smoothed-aggregation multigrid (quasi_static.md QS-3g) against
// hypre's BoomerAMG (Debian 12's hypre 2.26, with its systems options for elasticity: three
// functions, the dof's component given per equation) as the preconditioner of conjugate
// gradients, on the same stiffness matrices at the same answer: the peer block of
// bench_peer_calculix at three sizes and the coarse seated body (flesh on its bones and both
// cushions, the tangent at the built state, contact and rigid bodies aside). Each solves
// K u = K u* for a smooth u* to a residual of 1e-8 of the right-hand side and prints the setup
// and solve times, the iterations and the error against u*, one Markdown row per matrix and
// preconditioner with the machine (bench/run_multigrid_benchmark.sh writes them into
// bench/README.md).
// Usage: mpirun -n 1 bench_multigrid [--threads N] [--no-body]   (hypre needs MPI started)
#include <mpi.h>
#include <omp.h>

#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "HYPRE.h"
#include "HYPRE_parcsr_ls.h"
#include "machine.hpp"
#include "peer_block.hpp"
#include "seatfe/study/case_setup.hpp"
#include "seatfe/study/seating.hpp"
#include "solve/discretisation.hpp"
#include "solve/smoothed_aggregation.hpp"
#include "solve/tangent_assembly.hpp"

using namespace seatfe;
using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using Vec = Eigen::VectorXd;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// A stiffness matrix on the free equations with each equation's node, component and the
/// nodes' positions (the multigrids' near null space).
struct System {
  std::string name;
  Eigen::SparseMatrix<double> K;  // column-major, both triangles, as the solver holds it
  std::vector<int> node, component;
  std::vector<double> xyz;
};

/// The tangent of a model's solid blocks at its reference state on its free dofs.
System tangent_of(const Model& m, const std::string& name) {
  solve::detail::Discretisation d(m);
  std::vector<int> eq(d.dof_kind.size(), -1);
  System s;
  s.name = name;
  int n = 0;
  for (std::size_t k = 0; k < d.dof_kind.size(); ++k)
    if (d.dof_kind[k] == solve::detail::kFree) {
      eq[k] = n++;
      s.node.push_back(static_cast<int>(k / 3));
      s.component.push_back(static_cast<int>(k % 3));
    }
  s.xyz = d.X;
  solve::detail::TangentAssembly asmb(d.blocks, d.nodal_pressure, d.num_nodes(), eq, n);
  std::vector<std::vector<double>> hist;
  for (const auto& b : d.blocks) hist.emplace_back(b.size() * b.ngp, 0.0);
  std::vector<double> fint(d.X.size(), 0.0);
  std::string err;
  if (!asmb.evaluate(d.X.data(), d.X.data(), hist, fint, true, err)) {
    std::fprintf(stderr, "bench_multigrid: %s: %s\n", name.c_str(), err.c_str());
    std::exit(2);
  }
  s.K = asmb.matrix();
  // equations without any stiffness (nodes of no solid element: the seat's frame, rigid parts
  // handled elsewhere) are dropped
  std::vector<int> keep(static_cast<std::size_t>(n), -1);
  int m2 = 0;
  for (int q = 0; q < n; ++q)
    if (s.K.coeff(q, q) > 0.0) keep[q] = m2++;
  if (m2 < n) {
    std::vector<Eigen::Triplet<double>> t;
    for (int c = 0; c < s.K.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(s.K, c); it; ++it)
        if (keep[it.row()] >= 0 && keep[it.col()] >= 0)
          t.emplace_back(keep[it.row()], keep[it.col()], it.value());
    Eigen::SparseMatrix<double> K2(m2, m2);
    K2.setFromTriplets(t.begin(), t.end());
    std::vector<int> nn, cc;
    for (int q = 0; q < n; ++q)
      if (keep[q] >= 0) nn.push_back(s.node[q]), cc.push_back(s.component[q]);
    s.K = K2, s.node = nn, s.component = cc;
  }
  return s;
}

/// u*: a smooth field over the nodes' positions (lengths in mm).
Vec exact_solution(const System& s) {
  Vec u(s.K.rows());
  for (int q = 0; q < u.size(); ++q) {
    const double* x = &s.xyz[3 * static_cast<std::size_t>(s.node[q])];
    u[q] = std::sin(x[0] / 70.0 + s.component[q]) * std::cos(x[1] / 90.0) + x[2] / 400.0;
  }
  return u;
}

struct Result {
  double setup = 0, solve = 0, error = 0;
  int iterations = 0, levels = 0;
  bool ok = false;
};

/// Conjugate gradients preconditioned by one V-cycle of the library's multigrid.
Result with_smoothed_aggregation(const System& s, const Vec& b, const Vec& u) {
  Result r;
  double t0 = now();
  solve::detail::SmoothedAggregation amg;
  amg.set_nodes(s.node, s.component, s.xyz);
  r.ok = amg.setup(s.K);
  r.setup = now() - t0;
  r.levels = amg.levels();
  if (!r.ok) return r;
  const SpMat A = s.K;  // row-major for the products
  t0 = now();
  Vec x = Vec::Zero(b.size()), res = b, z = res;
  amg.apply(z.data());
  Vec p = z;
  double rz = res.dot(z);
  const double stop = 1e-8 * b.norm();
  for (r.iterations = 0; r.iterations < 2000 && res.norm() > stop; ++r.iterations) {
    const Vec Ap = A * p;
    const double alpha = rz / p.dot(Ap);
    x += alpha * p;
    res -= alpha * Ap;
    z = res;
    amg.apply(z.data());
    const double rz2 = res.dot(z);
    p = z + (rz2 / rz) * p;
    rz = rz2;
  }
  r.solve = now() - t0;
  r.ok = res.norm() <= stop;
  r.error = (x - u).norm() / u.norm();
  return r;
}

/// BoomerAMG's settings: the unknown approach (each component its own AMG, hypre's default
/// systems option), or nodal coarsening with the rigid-body modes interpolated (the GM
/// approach for elasticity; Baker, Kolev and Yang 2010).
enum class Amg { Unknown, NodalRigidModes };

/// The system with three equations for every node that has one (hypre's nodal coarsening needs
/// whole nodes): a constrained component is an identity row with a zero right-hand side.
struct WholeNodes {
  System s;
  std::vector<int> of;  ///< the original equation of each new one, -1 for an added row
};
WholeNodes whole_nodes(const System& in) {
  std::map<int, int> first;  // node -> its first new equation
  for (int q = 0; q < in.K.rows(); ++q) first.emplace(in.node[q], 0);
  int n = 0;
  for (auto& [node, e] : first) e = n, n += 3;
  WholeNodes w;
  w.s.name = in.name;
  w.s.xyz = in.xyz;
  w.of.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> to(static_cast<std::size_t>(in.K.rows()));
  for (int q = 0; q < in.K.rows(); ++q) {
    to[q] = first[in.node[q]] + in.component[q];
    w.of[to[q]] = q;
  }
  for (auto& [node, e] : first)
    for (int c = 0; c < 3; ++c) w.s.node.push_back(node), w.s.component.push_back(c);
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < in.K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(in.K, c); it; ++it)
      t.emplace_back(to[it.row()], to[it.col()], it.value());
  for (int i = 0; i < n; ++i)
    if (w.of[i] < 0) t.emplace_back(i, i, 1.0);
  w.s.K.resize(n, n);
  w.s.K.setFromTriplets(t.begin(), t.end());
  return w;
}

/// hypre's conjugate gradients preconditioned by one BoomerAMG V-cycle (systems AMG).
Result boomeramg_on(const System& s, const Vec& b, const Vec& u, Amg variant) {
  Result r;
  const int n = static_cast<int>(s.K.rows());
  const SpMat A = s.K;
  double t0 = now();
  HYPRE_IJMatrix ij;
  HYPRE_IJMatrixCreate(MPI_COMM_WORLD, 0, n - 1, 0, n - 1, &ij);
  HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
  std::vector<HYPRE_Int> sizes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    sizes[i] = static_cast<HYPRE_Int>(A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i]);
  HYPRE_IJMatrixSetRowSizes(ij, sizes.data());
  HYPRE_IJMatrixInitialize(ij);
  for (int i = 0; i < n; ++i) {
    HYPRE_Int row = i, nc = sizes[i];
    std::vector<HYPRE_BigInt> cols(A.innerIndexPtr() + A.outerIndexPtr()[i],
                                   A.innerIndexPtr() + A.outerIndexPtr()[i + 1]);
    HYPRE_IJMatrixSetValues(ij, 1, &nc, &row, cols.data(), A.valuePtr() + A.outerIndexPtr()[i]);
  }
  HYPRE_IJMatrixAssemble(ij);
  HYPRE_ParCSRMatrix par;
  HYPRE_IJMatrixGetObject(ij, reinterpret_cast<void**>(&par));
  auto vector = [&](const double* v, HYPRE_IJVector& iv) {
    HYPRE_IJVectorCreate(MPI_COMM_WORLD, 0, n - 1, &iv);
    HYPRE_IJVectorSetObjectType(iv, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(iv);
    std::vector<HYPRE_BigInt> idx(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) idx[i] = i;
    HYPRE_IJVectorSetValues(iv, n, idx.data(), v);
    HYPRE_IJVectorAssemble(iv);
    HYPRE_ParVector pv;
    HYPRE_IJVectorGetObject(iv, reinterpret_cast<void**>(&pv));
    return pv;
  };
  const Vec zero = Vec::Zero(n);
  HYPRE_IJVector ib, ix;
  HYPRE_ParVector pb = vector(b.data(), ib), px = vector(zero.data(), ix);
  HYPRE_Solver amg, pcg;
  HYPRE_BoomerAMGCreate(&amg);
  HYPRE_BoomerAMGSetNumFunctions(amg, 3);  // systems AMG: the unknown approach
  auto* dof_func = static_cast<HYPRE_Int*>(std::malloc(sizeof(HYPRE_Int) * std::size_t(n)));
  for (int i = 0; i < n; ++i) dof_func[i] = s.component[i];
  HYPRE_BoomerAMGSetDofFunc(amg, dof_func);  // hypre frees it with the solver
  HYPRE_BoomerAMGSetCoarsenType(amg, 10);    // HMIS
  HYPRE_BoomerAMGSetInterpType(amg, 6);      // extended+i
  HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
  std::vector<HYPRE_IJVector> modes_ij;
  std::vector<HYPRE_ParVector> modes;
  if (variant == Amg::Unknown) {
    HYPRE_BoomerAMGSetStrongThreshold(amg, 0.5);
  } else {
    HYPRE_BoomerAMGSetStrongThreshold(amg, 0.8);
    HYPRE_BoomerAMGSetNodal(amg, 4);  // node strength from the blocks' row-sum norm
    // the three rotations about the centroid (the translations are in the interpolation
    // already): hypre's interpolation vectors
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int q = 0; q < n; ++q)
      c += Eigen::Map<const Eigen::Vector3d>(&s.xyz[3 * std::size_t(s.node[q])]);
    c /= n;
    for (int axis = 0; axis < 3; ++axis) {
      Vec mode(n);
      for (int q = 0; q < n; ++q) {
        const Eigen::Vector3d x =
            Eigen::Map<const Eigen::Vector3d>(&s.xyz[3 * std::size_t(s.node[q])]) - c;
        const Eigen::Vector3d w = Eigen::Vector3d::Unit(axis).cross(x);
        mode[q] = w[s.component[q]];
      }
      modes_ij.emplace_back();
      modes.push_back(vector(mode.data(), modes_ij.back()));
    }
    HYPRE_BoomerAMGSetInterpVectors(amg, 3, modes.data());
    HYPRE_BoomerAMGSetInterpVecVariant(amg, 2);
  }
  HYPRE_BoomerAMGSetRelaxType(amg, 8);  // l1-scaled symmetric Gauss-Seidel: CG needs symmetry
  HYPRE_BoomerAMGSetMaxIter(amg, 1);
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_ParCSRPCGCreate(MPI_COMM_WORLD, &pcg);
  HYPRE_PCGSetTol(pcg, 1e-8);
  HYPRE_PCGSetTwoNorm(pcg, 1);
  HYPRE_PCGSetMaxIter(pcg, 2000);
  HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                      reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
  HYPRE_ParCSRPCGSetup(pcg, par, pb, px);
  r.setup = now() - t0;  // the matrix's copy into hypre included
  r.levels = 0;          // hypre 2.26 has no getter for the number of levels: printed as -
  t0 = now();
  HYPRE_ParCSRPCGSolve(pcg, par, pb, px);
  r.solve = now() - t0;
  HYPRE_Int its = 0;
  HYPRE_PCGGetNumIterations(pcg, &its);
  r.iterations = its;
  Vec x(n);
  std::vector<HYPRE_BigInt> idx(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) idx[i] = i;
  HYPRE_IJVectorGetValues(ix, n, idx.data(), x.data());
  const Vec res = b - A * x;
  r.ok = res.norm() <= 1.0001e-8 * b.norm();
  r.error = (x - u).norm() / u.norm();
  HYPRE_ParCSRPCGDestroy(pcg);
  HYPRE_BoomerAMGDestroy(amg);
  for (auto& m : modes_ij) HYPRE_IJVectorDestroy(m);
  HYPRE_IJVectorDestroy(ib);
  HYPRE_IJVectorDestroy(ix);
  HYPRE_IJMatrixDestroy(ij);
  return r;
}

/// BoomerAMG on the system with whole nodes; the error measured on the original equations.
Result with_boomeramg(const System& s, const Vec& b, const Vec& u, Amg variant) {
  const WholeNodes w = whole_nodes(s);
  Vec bw = Vec::Zero(w.s.K.rows()), uw = Vec::Zero(w.s.K.rows());
  for (int i = 0; i < bw.size(); ++i)
    if (w.of[i] >= 0) bw[i] = b[w.of[i]], uw[i] = u[w.of[i]];
  return boomeramg_on(w.s, bw, uw, variant);
}

void row(const std::string& machine, const System& s, const char* pc, const Result& r,
         int threads) {
  const std::string levels = r.levels > 0 ? std::to_string(r.levels) : "-";
  std::printf("| %s | %s | %ld | %d | %s | %s | %.2f | %d | %.2f | %.2f | %.1e |\n",
              machine.c_str(), s.name.c_str(), static_cast<long>(s.K.rows()), threads, pc,
              levels.c_str(), r.setup, r.iterations, r.solve, r.setup + r.solve, r.error);
  if (!r.ok) std::printf("(%s did not reach the tolerance on %s)\n", pc, s.name.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  HYPRE_Init();
  int threads = 2;
  bool body = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
    if (!std::strcmp(argv[i], "--no-body")) body = false;
  }
  omp_set_num_threads(threads);
  const std::string machine = bench::cpu_name();
  std::vector<System> systems;
  for (const bench::Level& L :
       {bench::Level{24, 24, 12}, bench::Level{38, 38, 19}, bench::Level{48, 48, 24}}) {
    BoxGrid g;
    const Model m = bench::block_model(L, g);
    systems.push_back(tangent_of(m, "peer block " + std::to_string(L.nx) + "x" +
                                        std::to_string(L.ny) + "x" + std::to_string(L.nz)));
  }
  if (body) {
    study::SeatingCase c = study::case_from_angles(
        0.0, 100.0, 1.74, 80.0,
        std::string(SEATFE_SOURCE_DIR) + "/data/foam/seat_foam_estimated.csv");
    study::use_coarse_body(c);
    study::apply_calibration(
        std::string(SEATFE_SOURCE_DIR) + "/data/calibration/seatfe_calibration.toml", c);
    const study::SeatingModel sm = study::build_seating_model(c);
    systems.push_back(tangent_of(sm.model, "coarse seated body SPA0"));
  }
  for (const System& s : systems) {
    const Vec u = exact_solution(s);
    const Vec b = s.K * u;
    row(machine, s, "smoothed aggregation (seatfe)", with_smoothed_aggregation(s, b, u), threads);
    row(machine, s, "BoomerAMG, unknown approach", with_boomeramg(s, b, u, Amg::Unknown), threads);
    row(machine, s, "BoomerAMG, nodal with rigid-body modes",
        with_boomeramg(s, b, u, Amg::NodalRigidModes), threads);
  }
  HYPRE_Finalize();
  MPI_Finalize();
  return 0;
}
