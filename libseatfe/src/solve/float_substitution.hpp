#pragma once
// Private: the forward and back substitutions of a supernodal Cholesky factor in single
// precision, as a preconditioner (docs/theory/quasi_static.md, QS-3c). CHOLMOD stays behind
// this header: the factor is handed over as its arrays.
#include <vector>

namespace seatfe::solve::detail {

/// The arrays of a supernodal LL^T factor of A(P, P) (CHOLMOD's layout: supernode s holds
/// columns super[s] .. super[s+1]-1, its rows rows[pi[s] ..], its values column-major at
/// x[px[s]], as many rows as the row list).
struct SupernodalView {
  int n = 0, nsuper = 0;
  const int* perm = nullptr;
  const int* super = nullptr;
  const int* pi = nullptr;
  const int* px = nullptr;
  const int* rows = nullptr;
  const double* x = nullptr;
};

class FloatSubstitution {
 public:
  /// Copies the factor's values to single precision (after each factorisation).
  void assign(const SupernodalView& L);
  void clear() { n_ = 0; }
  bool valid() const { return n_ > 0; }
  /// v <- A^-1 v through the single-precision factor: P^T L^-T L^-1 P v.
  void solve(double* v) const;

 private:
  int n_ = 0, nsuper_ = 0;
  std::vector<int> perm_, super_, pi_, px_, rows_;
  std::vector<float> x_;
  mutable std::vector<float> y_, w_;
};

}  // namespace seatfe::solve::detail
