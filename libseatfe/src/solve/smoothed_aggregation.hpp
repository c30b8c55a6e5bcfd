#pragma once
// Private: smoothed-aggregation algebraic multigrid (Vanek, Mandel and Brezina, Computing 56
// (1996) 179) for the symmetric tangent of a solid model, one V-cycle as the Newton solve's
// preconditioner where the model is too large to factorise (docs/theory/quasi_static.md,
// QS-3g). Aggregates of nodes, the rigid-body modes as the near null space, the tentative
// prolongator smoothed by one damped block-Jacobi step, Chebyshev smoothing with block-Jacobi
// on every level, the coarsest level by a sparse LDL^T.
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace seatfe::solve::detail {

class SmoothedAggregation {
 public:
  using SpMat = Eigen::SparseMatrix<double>;
  struct Options {
    int max_coarse = 1500;    ///< equations at which the hierarchy stops (its LDL^T)
    int max_levels = 10;      ///< levels at most, the finest one included
    double strength = 0.0;    ///< node pair strong where |A_ij| > strength sqrt(|A_ii| |A_jj|)
    int smoother_degree = 3;  ///< Chebyshev polynomial degree, before and after the coarse one
    double smoother_lower = 1.0 / 30.0;  ///< the smoothed part of the spectrum, of lambda_max
  };
  SmoothedAggregation();
  explicit SmoothedAggregation(Options o);
  ~SmoothedAggregation();
  SmoothedAggregation(SmoothedAggregation&&) noexcept;
  SmoothedAggregation& operator=(SmoothedAggregation&&) noexcept;

  /// The equations' nodes: node[q] the node of equation q (-1 for an equation without one, a
  /// rigid body's, which keeps its own coarse unknown), component[q] its axis 0-2 and xyz the
  /// nodes' positions (3 per node). Fixes the near null space (translations and rotations).
  void set_nodes(std::vector<int> node, std::vector<int> component, std::vector<double> xyz);
  /// Builds the hierarchy for K (square, both triangles stored, the equations of
  /// set_nodes()). The aggregates are kept while K's pattern stays the same. False, with
  /// error(), where a level cannot be built (a zero diagonal block, a singular coarsest one).
  bool setup(const SpMat& K);
  /// v <- M^-1 v: one V-cycle from zero
  void apply(double* v) const;
  bool valid() const;
  int levels() const;
  /// the levels' matrix entries over the finest one's
  double operator_complexity() const;
  const std::string& error() const { return error_; }

 private:
  struct Level;
  struct Impl;
  Options opt_;
  std::unique_ptr<Impl> impl_;
  std::string error_;
};

}  // namespace seatfe::solve::detail
