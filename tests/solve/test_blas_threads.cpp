// The BLAS thread guard (quasi_static.md QS-3d): the count it asks for while it lives, the
// previous one after; nothing where the BLAS has no thread control.
#include <gtest/gtest.h>

#include "solve/blas_threads.hpp"

namespace {

using seatfe::solve::detail::blas_threads;
using seatfe::solve::detail::ScopedBlasThreads;

TEST(BlasThreads, TheGuardSetsAndRestoresTheCount) {
  const int before = blas_threads();
  if (before == 0) GTEST_SKIP() << "this BLAS has no thread control (not OpenBLAS)";
  for (int n : {1, 2}) {
    {
      const ScopedBlasThreads guard(n);
      EXPECT_EQ(blas_threads(), n);
      {
        const ScopedBlasThreads inner(1);  // guards nest
        EXPECT_EQ(blas_threads(), 1);
      }
      EXPECT_EQ(blas_threads(), n);
    }
    EXPECT_EQ(blas_threads(), before);
  }
  {
    const ScopedBlasThreads none(0);  // no count asked for: no change
    EXPECT_EQ(blas_threads(), before);
  }
}

}  // namespace
