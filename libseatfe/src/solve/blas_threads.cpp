#include "blas_threads.hpp"

#include <dlfcn.h>

namespace seatfe::solve::detail {
namespace {

// OpenBLAS's thread control, looked up in the process (libblas.so.3 is whichever BLAS the
// system's alternatives chose; the reference BLAS has no threads and no such functions)
struct BlasControl {
  int (*get)() = nullptr;
  void (*set)(int) = nullptr;
  BlasControl() {
    get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    if (!get || !set) get = nullptr, set = nullptr;
  }
};

const BlasControl& control() {
  static const BlasControl c;
  return c;
}

}  // namespace

ScopedBlasThreads::ScopedBlasThreads(int threads) {
  const BlasControl& c = control();
  if (!c.set || threads <= 0) return;
  const int now = c.get();
  if (now == threads) return;
  previous_ = now;
  c.set(threads);
}

ScopedBlasThreads::~ScopedBlasThreads() {
  if (previous_ > 0) control().set(previous_);
}

int blas_threads() {
  const BlasControl& c = control();
  return c.get ? c.get() : 0;
}

}  // namespace seatfe::solve::detail
