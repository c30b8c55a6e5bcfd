// The C API's bookkeeping (docs/c-api.md): live handles, the last error, versions, names.
#include <mutex>
#include <unordered_map>

#include "handle.hpp"
#include "seatfe/core/version.hpp"

namespace seatfe::capi {

namespace {

thread_local std::string g_last_error;

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
/// live handles and how many calls use each now
std::unordered_map<const seatfe_model*, int>& registry() {
  static std::unordered_map<const seatfe_model*, int> r;
  return r;
}

}  // namespace

seatfe_status fail(seatfe_status status, const std::string& message) {
  g_last_error = message;
  return status;
}

void clear_error() { g_last_error.clear(); }

seatfe_status need(const void* p, const char* function, const char* what) {
  if (p) return SEATFE_OK;
  return fail(SEATFE_ERROR_NULL_ARGUMENT, std::string(function) + ": " + what + " is NULL");
}

seatfe_model* register_model(std::unique_ptr<seatfe_model> m) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  seatfe_model* p = m.release();
  registry()[p] = 0;
  return p;
}

seatfe_status unregister_and_free(seatfe_model* m) {
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    auto it = registry().find(m);
    if (it == registry().end())
      return fail(SEATFE_ERROR_INVALID_HANDLE,
                  "seatfe_free: not a live seatfe_model handle (never made, or already freed)");
    if (it->second > 0 || m->running.load())
      return fail(SEATFE_ERROR_BUSY,
                  "seatfe_free: the model is in use by another call (running?); cancel it first");
    registry().erase(it);
  }
  delete m;
  return SEATFE_OK;
}

Use::Use(const seatfe_model* m, const char* function, Mode mode) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto it = m ? registry().find(m) : registry().end();
  if (it == registry().end()) {
    status_ = fail(SEATFE_ERROR_INVALID_HANDLE,
                   std::string(function) + (m ? ": not a live seatfe_model handle (never made, or "
                                                "already freed)"
                                              : ": the model handle is NULL"));
    return;
  }
  seatfe_model* mm = const_cast<seatfe_model*>(m);  // the registry owns the handles
  if (mode != WhileRunning && mm->running.load()) {
    status_ = fail(SEATFE_ERROR_BUSY,
                   std::string(function) + ": the model is running (in another thread)");
    return;
  }
  if (mode == StartRun) {
    mm->running.store(true);
    started_run_ = true;
  }
  ++it->second;
  m_ = mm;
}

Use::~Use() {
  if (!m_) return;
  std::lock_guard<std::mutex> lock(registry_mutex());
  if (started_run_) m_->running.store(false);
  --registry()[m_];
}

}  // namespace seatfe::capi

using seatfe::capi::fail;

extern "C" {

const char* seatfe_version_string(void) { return seatfe::version(); }

void seatfe_version(int* major, int* minor, int* patch) {
  if (major) *major = seatfe::version_major();
  if (minor) *minor = seatfe::version_minor();
  if (patch) *patch = seatfe::version_patch();
}

int seatfe_api_version(void) { return SEATFE_C_API_VERSION; }

const char* seatfe_last_error(void) { return seatfe::capi::g_last_error.c_str(); }

const char* seatfe_status_name(seatfe_status s) {
  switch (s) {
    case SEATFE_OK:
      return "SEATFE_OK";
    case SEATFE_ERROR_NULL_ARGUMENT:
      return "SEATFE_ERROR_NULL_ARGUMENT";
    case SEATFE_ERROR_INVALID_HANDLE:
      return "SEATFE_ERROR_INVALID_HANDLE";
    case SEATFE_ERROR_INVALID_ARGUMENT:
      return "SEATFE_ERROR_INVALID_ARGUMENT";
    case SEATFE_ERROR_BUFFER_TOO_SMALL:
      return "SEATFE_ERROR_BUFFER_TOO_SMALL";
    case SEATFE_ERROR_INPUT:
      return "SEATFE_ERROR_INPUT";
    case SEATFE_ERROR_SOLVER:
      return "SEATFE_ERROR_SOLVER";
    case SEATFE_ERROR_CANCELLED:
      return "SEATFE_ERROR_CANCELLED";
    case SEATFE_ERROR_OUTPUT:
      return "SEATFE_ERROR_OUTPUT";
    case SEATFE_ERROR_NOT_AVAILABLE:
      return "SEATFE_ERROR_NOT_AVAILABLE";
    case SEATFE_ERROR_BUSY:
      return "SEATFE_ERROR_BUSY";
    case SEATFE_ERROR_INTERNAL:
      return "SEATFE_ERROR_INTERNAL";
    case SEATFE_STATUS_MAX_ENUM:
      break;
  }
  return "unknown seatfe_status";
}

}  // extern "C"
