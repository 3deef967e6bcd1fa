// The thread's last error, status names, versions, memory and resources of the C API.
#include <cstdlib>
#include <string>

#include "guard.h"
#include "somod/runtime/compile.h"

namespace somod::c {

namespace {
thread_local std::string lastError;
}  // namespace

void clearError() noexcept {
  lastError.clear();
}

somod_status fail(somod_status status, const std::string& message) noexcept {
  try {
    lastError = message;
  } catch (...) {
    lastError.clear();  // out of memory: the status still says what happened
  }
  return status;
}

somod_status failNull(const char* function, const char* argument) noexcept {
  return fail(SOMOD_ERROR_NULL_ARGUMENT, std::string(function) + ": " + argument + " is NULL");
}

somod_status failIndex(const char* function, const char* what, std::size_t index,
                       std::size_t count) noexcept {
  return fail(SOMOD_ERROR_INVALID_ARGUMENT, std::string(function) + ": " + what + " index " +
                                                std::to_string(index) + " is out of range (" +
                                                std::to_string(count) + " in all)");
}

}  // namespace somod::c

extern "C" {

int somod_api_version(void) {
  return SOMOD_C_API_VERSION;
}

const char* somod_version(void) {
  return SOMOD_VERSION;
}

const char* somod_status_name(somod_status status) {
  switch (status) {
    case SOMOD_OK:
      return "SOMOD_OK";
    case SOMOD_ERROR_NULL_ARGUMENT:
      return "SOMOD_ERROR_NULL_ARGUMENT";
    case SOMOD_ERROR_INVALID_ARGUMENT:
      return "SOMOD_ERROR_INVALID_ARGUMENT";
    case SOMOD_ERROR_IO:
      return "SOMOD_ERROR_IO";
    case SOMOD_ERROR_INVALID_INPUT:
      return "SOMOD_ERROR_INVALID_INPUT";
    case SOMOD_ERROR_UNSUPPORTED:
      return "SOMOD_ERROR_UNSUPPORTED";
    case SOMOD_ERROR_INTERNAL:
      return "SOMOD_ERROR_INTERNAL";
    case SOMOD_STATUS_RANGE_:
      break;
  }
  return "SOMOD_UNKNOWN_STATUS";
}

const char* somod_last_error(void) {
  return somod::c::lastError.c_str();
}

void somod_free(void* memory) {
  std::free(memory);
}

const char* somod_resource_dir(void) {
  static thread_local std::string dir;
  return somod::c::guardValue<const char*>(__func__, "", [](const char*) {
    dir = somod::runtime::resourceDir();
    return dir.c_str();
  });
}

}  // extern "C"
