#pragma once
// Private: the forward and back substitutions of a supernodal Cholesky factor, its values in
// single precision as a preconditioner (docs/theory/quasi_static.md, QS-3c) or in double (the
// arithmetic in double either way), on several
// threads where the factor is large (QS-3e). CHOLMOD stays behind this header: the factor is
// handed over as its arrays.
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
  const float* xf = nullptr;  // values computed in float (QS-3f), read in place of x's
};

/// T = float: the factor's values rounded to a copy of their own, or read where the view has
/// them in float (xf); T = double: the values read where the view has them (a factor read in
/// place must outlive the next assign or clear). The vectors and
/// the arithmetic are double for both: the solve is that of the stored factor's values.
template <typename T>
class SupernodalSubstitution {
 public:
  /// Takes the factor (after each factorisation) and splits its supernodal elimination tree
  /// among `threads` threads (0: OpenMP's maximum) when its values number at least
  /// `min_parallel` (QS-3e); below that, or on one thread, the solves are serial.
  void assign(const SupernodalView& L, int threads = 0, long min_parallel = 4L << 20);
  void clear() { n_ = 0; }
  bool valid() const { return n_ > 0; }
  /// v <- A^-1 v through the factor: P^T L^-T L^-1 P v.
  void solve(double* v) const;
  /// the threads the solves run on (1: serial)
  int threads() const { return nthreads_; }

 private:
  void split(int threads);
  // supernode s's forward elimination: y's columns of s solved, the rows below updated, those
  // from `top` on (rows of supernodes another thread's subtree shares) into `ytop` instead
  void forward(int s, double* y, double* w, double* ytop, int top) const;
  void back(int s, double* y, double* w) const;
  int n_ = 0, nsuper_ = 0, nthreads_ = 1;
  std::vector<int> perm_, super_, pi_, px_, rows_;
  std::vector<T> own_;    // the values' copy (float)
  const T* x_ = nullptr;  // the values
  // the split (QS-3e): each thread's supernodes in ascending order, the shared top ones, and
  // per supernode of a thread's subtree the first entry of its row list past that subtree
  std::vector<std::vector<int>> part_;
  std::vector<int> top_, top_from_;
  mutable std::vector<double> y_;  // the arithmetic in double whatever T (QS-3c)
  mutable std::vector<std::vector<double>> w_, ytop_;
};

using FloatSubstitution = SupernodalSubstitution<float>;
using DoubleSubstitution = SupernodalSubstitution<double>;

}  // namespace seatfe::solve::detail
