#pragma once
// Private: the numeric supernodal Cholesky factorisation of a symmetric matrix in single
// precision, on the supernodes and rows of a symbolic analysis (CHOLMOD's, handed over as its
// arrays), as the Newton solve's preconditioner (docs/theory/quasi_static.md, QS-3f). The
// dense kernels run in float, about twice the double kernels' rate on this project's machines;
// the substitutions read its values (supernodal_substitution.hpp).
#include <vector>

#include "supernodal_substitution.hpp"

namespace seatfe::solve::detail {

class FloatSupernodalCholesky {
 public:
  /// Takes the symbolic factor L of A(P, P) (its x unused) and A's pattern (compressed
  /// columns, n x n, sorted or not; only the entries on and below the diagonal are read, as
  /// CHOLMOD reads a lower symmetric matrix): where each of A's entries goes in the factor.
  /// An entry outside the factor's rows leaves it not analysed().
  void analyse(const SupernodalView& L, const int* Ap, const int* Ai);
  /// Factorises A + shift |diag A| (A's values in the analysed pattern's order). Returns L.n
  /// when every pivot was positive, else the factor column (of the permuted order) whose
  /// pivot was not; the values are then not a factor.
  long factorize(const double* Ax, double shift);
  /// the view of the last factorisation: the analysed arrays and the float values
  SupernodalView view() const;
  bool analysed() const { return n_ > 0; }
  void clear() { n_ = 0; }

 private:
  int n_ = 0, nsuper_ = 0;
  std::vector<int> perm_, super_, pi_, px_, rows_, col_super_;
  std::vector<long> dest_;  // A's entry p goes to x_[dest_[p]] (-1: above the diagonal)
  std::vector<char> diag_;  // A's entry p is a diagonal one
  std::vector<float> x_, c_;
  std::vector<int> head_, next_, lpos_, map_, rel_;
};

}  // namespace seatfe::solve::detail
