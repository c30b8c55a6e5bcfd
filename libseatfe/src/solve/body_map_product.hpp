#pragma once
// Private: the tangent on the equations, P^T (A + B) P + C, for the rigid bodies' map P
// (docs/theory/rigid.md RB-6, quasi_static.md QS-3a), without general sparse products.
#include <Eigen/SparseCore>
#include <array>
#include <vector>

namespace seatfe::solve::detail {

/// One row of P for a rigid node's dof: its change as a sum over up to three of its body's
/// equations (the centre's translation along the same axis, two rotation components).
struct BodyMapRow {
  int count = 0;
  std::array<int, 3> eq{};
  std::array<double, 3> coef{};
};

/// K = P^T (A + B) P + C. A and B are symmetric and square over the extended numbering: its
/// first `nfree` indices are the free dofs and map to themselves, index nfree + r is a rigid
/// node's dof with P's row rows[r]. The equations are the free dofs, then the bodies' unknowns
/// nfree..neq-1; C holds entries among the bodies' unknowns only. K is neq x neq, both
/// triangles, columns sorted; its pattern depends on the patterns of A and B and on which
/// equations the rows reach, not on the values.
Eigen::SparseMatrix<double> body_map_product(const Eigen::SparseMatrix<double>& A,
                                             const Eigen::SparseMatrix<double>& B, int nfree,
                                             int neq, const std::vector<BodyMapRow>& rows,
                                             const std::vector<Eigen::Triplet<double>>& C);

}  // namespace seatfe::solve::detail
