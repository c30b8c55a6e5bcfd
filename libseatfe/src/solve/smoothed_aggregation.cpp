#include "smoothed_aggregation.hpp"

#include <omp.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <random>

namespace seatfe::solve::detail {

namespace {

using RowMat = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// y = A x on the rows, in parallel, on A's pattern with the values `a` (A's own, or rounded to
/// float: QS-3g, the V-cycle's products read 8 bytes an entry instead of 12)
template <typename T>
void multiply_values(const RowMat& A, const T* a, const double* x, double* y) {
  const int n = static_cast<int>(A.rows());
  const int* p = A.outerIndexPtr();
  const int* j = A.innerIndexPtr();
#pragma omp parallel for schedule(static)
  for (int r = 0; r < n; ++r) {
    double s = 0.0;
    for (int k = p[r]; k < p[r + 1]; ++k) s += double(a[k]) * x[j[k]];
    y[r] = s;
  }
}

void multiply(const RowMat& A, const double* x, double* y) {
  multiply_values(A, A.valuePtr(), x, y);
}

void multiply(const RowMat& A, const std::vector<float>& values, const double* x, double* y) {
  multiply_values(A, values.data(), x, y);
}

/// the product of two row-major matrices, its rows in two halves on two threads
RowMat product(const RowMat& A, const RowMat& B) {
  const int threads = std::min(2, omp_get_max_threads());
  if (threads < 2 || A.rows() < 2000) return RowMat(A * B);
  const Eigen::Index h = A.rows() / 2;
  RowMat top, bottom;
#pragma omp parallel sections num_threads(2)
  {
#pragma omp section
    top = A.topRows(h) * B;
#pragma omp section
    bottom = A.bottomRows(A.rows() - h) * B;
  }
  RowMat C(A.rows(), B.cols());
  C.reserve(top.nonZeros() + bottom.nonZeros());
  // both halves compressed and sorted: their arrays one after the other
  C.resizeNonZeros(top.nonZeros() + bottom.nonZeros());
  std::copy(top.innerIndexPtr(), top.innerIndexPtr() + top.nonZeros(), C.innerIndexPtr());
  std::copy(bottom.innerIndexPtr(), bottom.innerIndexPtr() + bottom.nonZeros(),
            C.innerIndexPtr() + top.nonZeros());
  std::copy(top.valuePtr(), top.valuePtr() + top.nonZeros(), C.valuePtr());
  std::copy(bottom.valuePtr(), bottom.valuePtr() + bottom.nonZeros(),
            C.valuePtr() + top.nonZeros());
  std::copy(top.outerIndexPtr(), top.outerIndexPtr() + h + 1, C.outerIndexPtr());
  for (Eigen::Index r = 1; r <= A.rows() - h; ++r)
    C.outerIndexPtr()[h + r] = static_cast<int>(top.nonZeros()) + bottom.outerIndexPtr()[r];
  return C;
}

}  // namespace

struct SmoothedAggregation::Level {
  RowMat A, P, R;         // R = P^T
  std::vector<float> Af;  // A's values in float, for the V-cycle's products
  int n = 0;
  // nodes: the equations of node i are dofs[ptr[i]] .. dofs[ptr[i + 1] - 1]
  std::vector<int> ptr, dofs;
  std::vector<double> dinv;  // each node's inverse diagonal block, row-major, one after another
  std::vector<int> dinv_at;
  std::vector<double> B;  // near null space, n x k, column-major
  int k = 0;
  double lmax = 1.0;  // of D^-1 A
  mutable std::vector<double> r, d, z;

  void node_slots(std::vector<int>& node_of, std::vector<int>& slot) const;
  bool invert_blocks(const std::vector<int>& node_of, const std::vector<int>& slot,
                     std::vector<double>& dnorm, int& singular);
  void estimate_lmax(std::mt19937& rng);
  std::vector<std::vector<int>> strong_graph(const std::vector<int>& node_of,
                                             const std::vector<double>& dnorm,
                                             double strength) const;
  RowMat tentative(const std::vector<int>& agg, int count, Level& C) const;
  void smooth(const RowMat& Pt);

  /// z = D^-1 r on the node blocks (QS-3g)
  void block_jacobi(const double* rin, double* zout) const {
    const int nn = static_cast<int>(ptr.size()) - 1;
#pragma omp parallel for schedule(static)
    for (int i = 0; i < nn; ++i) {
      const int b = ptr[i + 1] - ptr[i];
      const double* D = dinv.data() + dinv_at[i];
      const int* q = dofs.data() + ptr[i];
      double t[6];
      for (int a = 0; a < b; ++a) {
        double s = 0.0;
        for (int c = 0; c < b; ++c) s += D[a * b + c] * rin[q[c]];
        t[a] = s;
      }
      for (int a = 0; a < b; ++a) zout[q[a]] = t[a];
    }
  }
  /// x improved towards A x = b by the Chebyshev polynomial of D^-1 A of the given degree on
  /// [lower lmax, lmax] (Saad, Iterative Methods for Sparse Linear Systems, 2nd ed., Alg.
  /// 12.1; QS-3g); x zero on entry where `zero`
  void chebyshev(const double* b, double* x, int degree, double lower, bool zero) const {
    // (x is zero on entry where `zero`: its residual is b)
    const double beta = lmax, alpha = lower * lmax;
    const double theta = 0.5 * (beta + alpha), delta = 0.5 * (beta - alpha);
    const double sigma = theta / delta;
    double rho = 1.0 / sigma;
    double* rr = r.data();
    double* dd = d.data();
    double* zz = z.data();
    if (zero)
      std::copy(b, b + n, r.begin());
    else {
      multiply(A, Af, x, rr);
#pragma omp parallel for schedule(static)
      for (int q = 0; q < n; ++q) rr[q] = b[q] - rr[q];
    }
    block_jacobi(rr, zz);
#pragma omp parallel for schedule(static)
    for (int q = 0; q < n; ++q) dd[q] = zz[q] / theta;
    for (int it = 0; it < degree; ++it) {
#pragma omp parallel for schedule(static)
      for (int q = 0; q < n; ++q) x[q] += dd[q];
      if (it + 1 == degree) break;
      multiply(A, Af, dd, zz);
#pragma omp parallel for schedule(static)
      for (int q = 0; q < n; ++q) rr[q] -= zz[q];
      block_jacobi(rr, zz);
      const double rho1 = 1.0 / (2.0 * sigma - rho);
      const double c1 = rho1 * rho, c2 = 2.0 * rho1 / delta;
#pragma omp parallel for schedule(static)
      for (int q = 0; q < n; ++q) dd[q] = c1 * dd[q] + c2 * zz[q];
      rho = rho1;
    }
  }
};

struct SmoothedAggregation::Impl {
  std::vector<Level> levels;
  Eigen::SimplicialLDLT<SpMat> coarse;
  SpMat coarse_A;
  // the finest level's aggregates, kept while the pattern is the same
  std::vector<int> outer, inner;
  std::vector<std::vector<int>> aggregates;  // per level, each node's aggregate
  std::vector<int> node, component;
  std::vector<double> xyz;
  double fine_nnz = 0.0, all_nnz = 0.0;
  mutable std::vector<std::vector<double>> vb, vx;  // each level's right-hand side and answer

  Level finest_level(const SpMat& K) const;
  std::vector<int> aggregates_of(int lev, const std::vector<int>& node_of,
                                 const std::vector<double>& dnorm, double strength, int& count);
};

SmoothedAggregation::SmoothedAggregation() : SmoothedAggregation(Options{}) {}
SmoothedAggregation::SmoothedAggregation(Options o) : opt_(o), impl_(std::make_unique<Impl>()) {}
SmoothedAggregation::~SmoothedAggregation() = default;
SmoothedAggregation::SmoothedAggregation(SmoothedAggregation&&) noexcept = default;
SmoothedAggregation& SmoothedAggregation::operator=(SmoothedAggregation&&) noexcept = default;

void SmoothedAggregation::set_nodes(std::vector<int> node, std::vector<int> component,
                                    std::vector<double> xyz) {
  impl_->node = std::move(node);
  impl_->component = std::move(component);
  impl_->xyz = std::move(xyz);
  impl_->outer.clear();  // new aggregates at the next setup
}

bool SmoothedAggregation::valid() const { return !impl_->levels.empty(); }
int SmoothedAggregation::levels() const { return static_cast<int>(impl_->levels.size()); }
double SmoothedAggregation::operator_complexity() const {
  return impl_->fine_nnz > 0.0 ? impl_->all_nnz / impl_->fine_nnz : 0.0;
}

namespace {

/// Greedy aggregation of the nodes on the strong graph (Vanek, Mandel and Brezina 1996, the
/// three passes; QS-3g): a node whose strong neighbours are all free takes them as its
/// aggregate; the rest join a neighbouring aggregate; what is left forms aggregates of its own
std::vector<int> aggregate(const std::vector<std::vector<int>>& graph, int& count) {
  const int nn = static_cast<int>(graph.size());
  std::vector<int> agg(nn, -1);
  count = 0;
  for (int i = 0; i < nn; ++i) {
    if (agg[i] >= 0 || graph[i].empty()) continue;
    bool free = true;
    for (int j : graph[i]) free = free && agg[j] < 0;
    if (!free) continue;
    agg[i] = count;
    for (int j : graph[i]) agg[j] = count;
    ++count;
  }
  std::vector<int> first = agg;
  for (int i = 0; i < nn; ++i) {
    if (agg[i] >= 0) continue;
    for (int j : graph[i])
      if (first[j] >= 0) {
        agg[i] = first[j];
        break;
      }
  }
  for (int i = 0; i < nn; ++i) {
    if (agg[i] >= 0) continue;
    agg[i] = count;
    for (int j : graph[i])
      if (agg[j] < 0) agg[j] = count;
    ++count;
  }
  return agg;
}

}  // namespace

namespace {

/// model node -> level node for each equation (a body's equation is a node of its own), and the
/// node count
std::vector<int> equation_nodes(const std::vector<int>& node, int& nodes) {
  const int n0 = static_cast<int>(node.size());
  std::vector<int> id;  // model node -> level node
  for (int q = 0; q < n0; ++q)
    if (node[q] >= static_cast<int>(id.size())) id.resize(node[q] + 1, -1);
  std::vector<int> of(n0);
  nodes = 0;
  for (int q = 0; q < n0; ++q) {
    const int nd = node[q];
    if (nd < 0)
      of[q] = nodes++;
    else {
      if (id[nd] < 0) id[nd] = nodes++;
      of[q] = id[nd];
    }
  }
  return of;
}

/// the modified Gram-Schmidt thin QR of an aggregate's near null space rows Ba, columns of
/// rank below 1e-10 of the largest dropped (QS-3g); Q's kept columns and R's kept rows
int thin_qr(const Eigen::MatrixXd& Ba, Eigen::MatrixXd& Q, Eigen::MatrixXd& R) {
  const int mrows = static_cast<int>(Ba.rows()), k = static_cast<int>(Ba.cols());
  Q.resize(mrows, k);
  R = Eigen::MatrixXd::Zero(k, k);
  int rank = 0;
  double scale = 0.0;
  for (int c = 0; c < k; ++c) scale = std::max(scale, Ba.col(c).norm());
  for (int c = 0; c < k; ++c) {
    Eigen::VectorXd v = Ba.col(c);
    for (int j = 0; j < rank; ++j) {
      const double h = Q.col(j).dot(v);
      R(j, c) = h;
      v -= h * Q.col(j);
    }
    const double nv = v.norm();
    if (nv > 1e-10 * scale && rank < mrows) {
      Q.col(rank) = v / nv;
      R(rank, c) = nv;
      ++rank;
    }
  }
  return rank;
}

}  // namespace

/// the finest level: K, its nodes, and the rigid-body modes about the centroid in units of the
/// model's size (translations and rotations, QS-3g)
SmoothedAggregation::Level SmoothedAggregation::Impl::finest_level(const SpMat& K) const {
  Level L0;
  L0.A = K;  // symmetric: its compressed columns are its rows
  L0.A.makeCompressed();
  const int n0 = static_cast<int>(K.rows());
  L0.n = n0;
  int nodes = 0;
  const std::vector<int> of = equation_nodes(node, nodes);
  L0.ptr.assign(nodes + 1, 0);
  for (int q = 0; q < n0; ++q) ++L0.ptr[of[q] + 1];
  for (int i = 0; i < nodes; ++i) L0.ptr[i + 1] += L0.ptr[i];
  L0.dofs.resize(n0);
  std::vector<int> fill(L0.ptr.begin(), L0.ptr.end() - 1);
  for (int q = 0; q < n0; ++q) L0.dofs[fill[of[q]]++] = q;
  const auto at = [&](int q) { return Eigen::Map<const Eigen::Vector3d>(&xyz[3 * node[q]]); };
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  int counted = 0;
  for (int q = 0; q < n0; ++q)
    if (node[q] >= 0) c += at(q), ++counted;
  if (counted) c /= counted;
  double size = 0.0;
  for (int q = 0; q < n0; ++q)
    if (node[q] >= 0) size = std::max(size, (at(q) - c).norm());
  if (!(size > 0.0)) size = 1.0;
  L0.k = 6;
  L0.B.assign(std::size_t(n0) * 6, 0.0);
  for (int q = 0; q < n0; ++q) {
    const int cpt = component[q];
    L0.B[std::size_t(cpt) * n0 + q] = 1.0;
    if (node[q] < 0) continue;  // a body's equation: its own mode
    const Eigen::Vector3d x = (at(q) - c) / size;
    for (int a = 0; a < 3; ++a)  // rotation about axis a: (e_a x x) has component cpt
      L0.B[std::size_t(3 + a) * n0 + q] = Eigen::Vector3d::Unit(a).cross(x)[cpt];
  }
  return L0;
}

/// each equation's node and its place in the node's block
void SmoothedAggregation::Level::node_slots(std::vector<int>& node_of,
                                            std::vector<int>& slot) const {
  node_of.resize(n);
  slot.resize(n);
  const int nn = static_cast<int>(ptr.size()) - 1;
  for (int i = 0; i < nn; ++i)
    for (int a = ptr[i]; a < ptr[i + 1]; ++a) node_of[dofs[a]] = i, slot[dofs[a]] = a - ptr[i];
}

/// each node's diagonal block inverted in place (dinv), its Frobenius norm in dnorm; false
/// with the node when a block is singular
bool SmoothedAggregation::Level::invert_blocks(const std::vector<int>& node_of,
                                               const std::vector<int>& slot,
                                               std::vector<double>& dnorm, int& singular) {
  const int nn = static_cast<int>(ptr.size()) - 1;
  dinv_at.assign(nn + 1, 0);
  for (int i = 0; i < nn; ++i) {
    const int b = ptr[i + 1] - ptr[i];
    dinv_at[i + 1] = dinv_at[i] + b * b;
  }
  dinv.assign(dinv_at[nn], 0.0);
  for (int row = 0; row < n; ++row) {
    const int i = node_of[row];
    const int b = ptr[i + 1] - ptr[i];
    for (RowMat::InnerIterator it(A, row); it; ++it)
      if (node_of[it.col()] == i) dinv[dinv_at[i] + slot[row] * b + slot[it.col()]] = it.value();
  }
  dnorm.assign(nn, 0.0);
  for (int i = 0; i < nn; ++i) {
    const int b = ptr[i + 1] - ptr[i];
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> D(
        dinv.data() + dinv_at[i], b, b);
    dnorm[i] = D.norm();
    const Eigen::MatrixXd Dm = D;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(Dm);
    if (!lu.isInvertible()) {
      singular = i;
      return false;
    }
    D = lu.inverse();
  }
  return true;
}

/// lambda_max of D^-1 A by power iteration (10 iterations, a tenth added; QS-3g)
void SmoothedAggregation::Level::estimate_lmax(std::mt19937& rng) {
  r.assign(n, 0.0);
  d.assign(n, 0.0);
  z.assign(n, 0.0);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(n), w(n);
  for (double& x : v) x = u(rng);
  double lam = 0.0;
  for (int it = 0; it < 10; ++it) {
    double nv = 0.0;
    for (double x : v) nv += x * x;
    nv = std::sqrt(nv);
    if (!(nv > 0.0)) break;
    for (double& x : v) x /= nv;
    multiply(A, v.data(), w.data());
    block_jacobi(w.data(), v.data());
    lam = 0.0;
    for (double x : v) lam += x * x;
    lam = std::sqrt(lam);
  }
  lmax = 1.1 * std::max(lam, 1e-300);
}

/// the strong graph of the nodes: j is a strong neighbour of i when the norm of block (i, j)
/// exceeds `strength` sqrt(|D_i| |D_j|) (Vanek, Mandel and Brezina 1996; QS-3g)
std::vector<std::vector<int>> SmoothedAggregation::Level::strong_graph(
    const std::vector<int>& node_of, const std::vector<double>& dnorm, double strength) const {
  const int nn = static_cast<int>(ptr.size()) - 1;
  std::vector<std::vector<std::pair<int, double>>> blocks(nn);
  for (int row = 0; row < n; ++row)
    for (RowMat::InnerIterator it(A, row); it; ++it)
      blocks[node_of[row]].push_back({node_of[it.col()], it.value() * it.value()});
  std::vector<std::vector<int>> graph(nn);
  for (int i = 0; i < nn; ++i) {
    std::sort(blocks[i].begin(), blocks[i].end());
    for (std::size_t a = 0; a < blocks[i].size();) {
      const int j = blocks[i][a].first;
      double s = 0.0;
      for (; a < blocks[i].size() && blocks[i][a].first == j; ++a) s += blocks[i][a].second;
      if (j != i && std::sqrt(s) > strength * std::sqrt(dnorm[i] * dnorm[j])) graph[i].push_back(j);
    }
    std::vector<std::pair<int, double>>().swap(blocks[i]);
  }
  return graph;
}

/// the tentative prolongator: each aggregate's near null space orthonormalised (thin QR); the
/// coarse level's nodes (one per aggregate) and near null space (the QR's R) set in C
RowMat SmoothedAggregation::Level::tentative(const std::vector<int>& agg, int count,
                                             Level& C) const {
  const int nn = static_cast<int>(ptr.size()) - 1;
  std::vector<std::vector<int>> members(count);
  for (int i = 0; i < nn; ++i) members[agg[i]].push_back(i);
  C.k = k;
  std::vector<Eigen::Triplet<double>> tp;
  tp.reserve(std::size_t(n) * k);
  std::vector<std::vector<double>> cb;  // coarse rows of B
  C.ptr.assign(1, 0);
  int nc = 0;
  for (int a = 0; a < count; ++a) {
    std::vector<int> rows;
    for (int i : members[a])
      for (int s = ptr[i]; s < ptr[i + 1]; ++s) rows.push_back(dofs[s]);
    const int mrows = static_cast<int>(rows.size());
    Eigen::MatrixXd Ba(mrows, k), Q, Rr;
    for (int row = 0; row < mrows; ++row)
      for (int c = 0; c < k; ++c) Ba(row, c) = B[std::size_t(c) * n + rows[row]];
    const int rank = thin_qr(Ba, Q, Rr);
    for (int j = 0; j < rank; ++j) {
      for (int row = 0; row < mrows; ++row)
        if (Q(row, j) != 0.0) tp.emplace_back(rows[row], nc + j, Q(row, j));
      cb.emplace_back(k);
      for (int c = 0; c < k; ++c) cb.back()[c] = Rr(j, c);
    }
    nc += rank;
    C.ptr.push_back(nc);
  }
  C.n = nc;
  C.dofs.resize(nc);
  for (int q = 0; q < nc; ++q) C.dofs[q] = q;
  C.B.assign(std::size_t(nc) * C.k, 0.0);
  for (int q = 0; q < nc; ++q)
    for (int c = 0; c < C.k; ++c) C.B[std::size_t(c) * nc + q] = cb[q][c];
  RowMat Pt(n, nc);
  Pt.setFromTriplets(tp.begin(), tp.end());
  return Pt;
}

/// P = (I - omega D^-1 A) P_tent, omega = 4 / (3 lambda_max) (Vanek et al. 1996; QS-3g), and
/// R = P^T
void SmoothedAggregation::Level::smooth(const RowMat& Pt) {
  const int nn = static_cast<int>(ptr.size()) - 1;
  std::vector<Eigen::Triplet<double>> dt;
  dt.reserve(dinv.size());
  for (int i = 0; i < nn; ++i) {
    const int b = ptr[i + 1] - ptr[i];
    for (int x = 0; x < b; ++x)
      for (int y = 0; y < b; ++y)
        dt.emplace_back(dofs[ptr[i] + x], dofs[ptr[i] + y], dinv[dinv_at[i] + x * b + y]);
  }
  RowMat Dinv(n, n);
  Dinv.setFromTriplets(dt.begin(), dt.end());
  const double omega = 4.0 / (3.0 * lmax);
  const RowMat AP = product(A, Pt);
  P = Pt - omega * RowMat(Dinv * AP);
  P.prune(0.0);
  R = P.transpose();
}

/// the aggregates of level `lev`: kept from the last setup on the same pattern, or new ones on
/// its strong graph
std::vector<int> SmoothedAggregation::Impl::aggregates_of(int lev, const std::vector<int>& node_of,
                                                          const std::vector<double>& dnorm,
                                                          double strength, int& count) {
  const Level& L = levels[lev];
  const int nn = static_cast<int>(L.ptr.size()) - 1;
  if (static_cast<int>(aggregates.size()) > lev && static_cast<int>(aggregates[lev].size()) == nn) {
    const std::vector<int>& agg = aggregates[lev];
    count = agg.empty() ? 0 : *std::max_element(agg.begin(), agg.end()) + 1;
    return agg;
  }
  std::vector<int> agg = aggregate(L.strong_graph(node_of, dnorm, strength), count);
  if (static_cast<int>(aggregates.size()) <= lev) aggregates.resize(lev + 1);
  aggregates[lev] = agg;
  return agg;
}

bool SmoothedAggregation::setup(const SpMat& K) {
  Impl& m = *impl_;
  error_.clear();
  m.levels.clear();
  const auto fail = [&](const std::string& message) {
    error_ = "multigrid: " + message;
    m.levels.clear();
    return false;
  };
  const int n0 = static_cast<int>(K.rows());
  if (static_cast<int>(m.node.size()) != n0)
    return fail(std::to_string(m.node.size()) + " equation nodes for " + std::to_string(n0) +
                " equations");
  const bool same = K.nonZeros() == static_cast<Eigen::Index>(m.inner.size()) &&
                    std::equal(m.inner.begin(), m.inner.end(), K.innerIndexPtr()) &&
                    std::equal(m.outer.begin(), m.outer.end(), K.outerIndexPtr());
  if (!same) {
    m.inner.assign(K.innerIndexPtr(), K.innerIndexPtr() + K.nonZeros());
    m.outer.assign(K.outerIndexPtr(), K.outerIndexPtr() + K.outerSize() + 1);
    m.aggregates.clear();
  }
  m.levels.push_back(m.finest_level(K));
  m.fine_nnz = static_cast<double>(m.levels[0].A.nonZeros());
  m.all_nnz = m.fine_nnz;
  std::mt19937 rng(12345);
  for (int lev = 0;; ++lev) {
    Level& L = m.levels[lev];
    L.Af.assign(L.A.valuePtr(), L.A.valuePtr() + L.A.nonZeros());
    std::vector<int> node_of, slot;
    std::vector<double> dnorm;
    L.node_slots(node_of, slot);
    int singular = -1;
    if (!L.invert_blocks(node_of, slot, dnorm, singular))
      return fail("level " + std::to_string(lev) + " node block " + std::to_string(singular) +
                  " is singular");
    L.estimate_lmax(rng);
    if (L.n <= opt_.max_coarse || lev + 1 >= opt_.max_levels) break;
    int count = 0;
    const std::vector<int> agg = m.aggregates_of(lev, node_of, dnorm, opt_.strength, count);
    if (count >= static_cast<int>(L.ptr.size()) - 1) break;  // no coarsening
    Level C;
    L.smooth(L.tentative(agg, count, C));
    C.A = product(L.R, product(L.A, L.P));  // the Galerkin coarse operator R A P
    C.A.makeCompressed();
    m.all_nnz += static_cast<double>(C.A.nonZeros());
    m.levels.push_back(std::move(C));
  }
  // the coarsest level by LDL^T (an iterate's tangent may be indefinite); solved, not smoothed
  const Level& last = m.levels.back();
  m.coarse_A = SpMat(last.A);
  m.coarse.compute(m.coarse_A);
  if (m.coarse.info() != Eigen::Success)
    return fail("the coarsest level (" + std::to_string(last.n) +
                " equations) could not be factorised");
  return true;
}

void SmoothedAggregation::apply(double* v) const {
  const Impl& m = *impl_;
  const int nl = static_cast<int>(m.levels.size());
  // the V-cycle from zero: b on each level is the restricted residual (QS-3g)
  std::vector<std::vector<double>>& b = m.vb;
  std::vector<std::vector<double>>& x = m.vx;
  b.resize(nl);
  x.resize(nl);
  b[0].assign(v, v + m.levels[0].n);
  for (int l = 0; l < nl; ++l) x[l].assign(m.levels[l].n, 0.0);
  for (int l = 0; l + 1 < nl; ++l) {
    const Level& L = m.levels[l];
    L.chebyshev(b[l].data(), x[l].data(), opt_.smoother_degree, opt_.smoother_lower, true);
    multiply(L.A, L.Af, x[l].data(), L.r.data());
    double* r = L.r.data();
    const double* bl = b[l].data();
#pragma omp parallel for schedule(static)
    for (int q = 0; q < L.n; ++q) r[q] = bl[q] - r[q];
    b[l + 1].assign(m.levels[l + 1].n, 0.0);
    multiply(L.R, L.r.data(), b[l + 1].data());
  }
  {
    const Eigen::Map<const Eigen::VectorXd> rhs(b[nl - 1].data(), m.levels[nl - 1].n);
    Eigen::Map<Eigen::VectorXd>(x[nl - 1].data(), m.levels[nl - 1].n) = m.coarse.solve(rhs);
  }
  for (int l = nl - 2; l >= 0; --l) {
    const Level& L = m.levels[l];
    multiply(L.P, x[l + 1].data(), L.z.data());
    double* xl = x[l].data();
    const double* zl = L.z.data();
#pragma omp parallel for schedule(static)
    for (int q = 0; q < L.n; ++q) xl[q] += zl[q];
    L.chebyshev(b[l].data(), x[l].data(), opt_.smoother_degree, opt_.smoother_lower, false);
  }
  std::copy(x[0].begin(), x[0].end(), v);
}

}  // namespace seatfe::solve::detail
