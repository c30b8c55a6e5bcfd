#pragma once
// The BLAS library's own thread count, where the library exposes one (OpenBLAS), for the
// direct solver's kernels: the factorisation's dense updates on all cores, the substitutions
// (one right-hand side, memory-bound) on one (quasi_static.md, QS-3d).

namespace seatfe::solve::detail {

/// The BLAS threads while the guard lives; nothing where the BLAS has no thread control.
class ScopedBlasThreads {
 public:
  explicit ScopedBlasThreads(int threads);
  ~ScopedBlasThreads();
  ScopedBlasThreads(const ScopedBlasThreads&) = delete;
  ScopedBlasThreads& operator=(const ScopedBlasThreads&) = delete;

 private:
  int previous_ = 0;  // 0: no control or no change
};

/// The BLAS library's thread count (0 where it does not say).
int blas_threads();

}  // namespace seatfe::solve::detail
