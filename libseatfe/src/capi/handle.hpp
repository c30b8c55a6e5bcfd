#pragma once
// Inside the C API (docs/c-api.md): the model handle, the registry that tells live handles from
// dead ones, the thread-local last error, and the guard that turns exceptions into statuses.
// Nothing here is visible outside libseatfe_c.
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seatfe/core/error.hpp"
#include "seatfe/measure/frame.hpp"
#include "seatfe/mesh/model.hpp"
#include "seatfe/seatfe.h"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/state_fields.hpp"
#include "seatfe/study/seating.hpp"

struct seatfe_model {
  std::string name;
  seatfe::Model deck;                                    ///< a deck's model
  std::unique_ptr<seatfe::study::SeatingModel> seating;  ///< or a seating model
  /// what SEATFE_SOLVER_DEFAULT runs: the deck's method, the scenario's, or for a seating model
  /// built from angles its static equilibrium (study.md ST-2)
  seatfe_solver default_solver = SEATFE_SOLVER_EXPLICIT;
  seatfe_solver solver = SEATFE_SOLVER_DEFAULT;
  int threads = 0;
  // results of the last run
  bool have_results = false;
  seatfe::solve::RunResult result;
  std::vector<double> u, v;
  seatfe::solve::StateFields fields;
  std::optional<seatfe::measure::Frame> frame;
  // between threads
  std::atomic<bool> cancel{false};
  std::atomic<bool> running{false};

  const seatfe::Model& model() const { return seating ? seating->model : deck; }
  seatfe::Model& model() { return seating ? seating->model : deck; }
};

namespace seatfe::capi {

/// Records this thread's last error and returns the status.
seatfe_status fail(seatfe_status status, const std::string& message);
void clear_error();

/// Makes a handle live.
seatfe_model* register_model(std::unique_ptr<seatfe_model> m);
/// Ends a live handle (BUSY while it is in use or running).
seatfe_status unregister_and_free(seatfe_model* m);

/// One call's use of a handle: checks that it is live (and, unless allowed, not running) and
/// keeps seatfe_free away until the call ends. start_run marks the model running, atomically
/// with the check.
class Use {
 public:
  enum Mode { Read, WhileRunning, StartRun };
  Use(const seatfe_model* m, const char* function, Mode mode = Read);
  ~Use();
  Use(const Use&) = delete;
  Use& operator=(const Use&) = delete;
  seatfe_status status() const { return status_; }
  seatfe_model& operator*() const { return *m_; }
  seatfe_model* operator->() const { return m_; }

 private:
  seatfe_model* m_ = nullptr;
  seatfe_status status_ = SEATFE_OK;
  bool started_run_ = false;
};

/// Runs body() and turns every exception into a status with its message (prefixed by the
/// function's name); the C side never sees a C++ exception.
template <class F>
seatfe_status guarded(const char* function, F&& body) noexcept {
  try {
    clear_error();
    return body();
  } catch (const InputError& e) {
    return fail(SEATFE_ERROR_INPUT, std::string(function) + ": " + e.what());
  } catch (const std::bad_alloc&) {
    return fail(SEATFE_ERROR_INTERNAL, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(SEATFE_ERROR_INTERNAL, std::string(function) + ": " + e.what());
  } catch (...) {
    return fail(SEATFE_ERROR_INTERNAL, std::string(function) + ": unknown failure");
  }
}

/// NULL checks of output pointers, each named in the message.
seatfe_status need(const void* p, const char* function, const char* what);

/// Copies n values into out when capacity allows; *needed (if given) = n.
template <class T>
seatfe_status copy_out(const T* values, std::size_t n, T* out, std::size_t capacity,
                       std::size_t* needed, const char* function) {
  if (needed) *needed = n;
  if (out == nullptr && capacity == 0 && needed) return SEATFE_OK;  // a size query
  if (out == nullptr)
    return fail(SEATFE_ERROR_NULL_ARGUMENT, std::string(function) + ": NULL array");
  if (capacity < n)
    return fail(SEATFE_ERROR_BUFFER_TOO_SMALL, std::string(function) + ": the array holds " +
                                                   std::to_string(capacity) + " values, " +
                                                   std::to_string(n) + " are needed");
  for (std::size_t i = 0; i < n; ++i) out[i] = values[i];
  return SEATFE_OK;
}

}  // namespace seatfe::capi
