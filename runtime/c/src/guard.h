// Errors of the C API: the thread's last error message, and the guards that keep every
// exception on this side of the boundary.
#pragma once

#include <exception>
#include <new>
#include <string>
#include <vector>

#include "somod/somod_c.h"

namespace somod::c {

/// Clears the thread's last error (every entry point starts with it).
void clearError() noexcept;
/// Sets the thread's last error and returns status.
somod_status fail(somod_status status, const std::string& message) noexcept;
/// Sets the last error for a NULL argument and returns SOMOD_ERROR_NULL_ARGUMENT.
somod_status failNull(const char* function, const char* argument) noexcept;
/// Sets the last error for an index out of range and returns SOMOD_ERROR_INVALID_ARGUMENT.
somod_status failIndex(const char* function, const char* what, std::size_t index,
                       std::size_t count) noexcept;

/// For getters: sets the NULL-argument error and returns T's empty value (0, NULL).
template <typename T>
T missing(const char* function, const char* argument) noexcept {
  failNull(function, argument);
  return T{};
}

/// For getters: the item at index, or NULL with the out-of-range error set.
template <typename V>
const V* itemAt(const char* function, const char* what, const std::vector<V>& items,
                std::size_t index) noexcept {
  if (index < items.size()) return &items[index];
  failIndex(function, what, index, items.size());
  return nullptr;
}

/// Runs f(function), turning any exception into SOMOD_ERROR_INTERNAL with the last error
/// set. function is the entry point's name (__func__), for messages.
template <typename F>
somod_status guard(const char* function, F&& f) noexcept {
  clearError();
  try {
    return f(function);
  } catch (const std::bad_alloc&) {
    return fail(SOMOD_ERROR_INTERNAL, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(SOMOD_ERROR_INTERNAL, std::string(function) + ": internal error: " + e.what());
  } catch (...) {
    return fail(SOMOD_ERROR_INTERNAL, std::string(function) + ": internal error");
  }
}

/// Runs f(function) for a getter: any exception gives fallback, with the last error set.
template <typename T, typename F>
T guardValue(const char* function, T fallback, F&& f) noexcept {
  clearError();
  try {
    return f(function);
  } catch (const std::bad_alloc&) {
    fail(SOMOD_ERROR_INTERNAL, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    fail(SOMOD_ERROR_INTERNAL, std::string(function) + ": internal error: " + e.what());
  } catch (...) {
    fail(SOMOD_ERROR_INTERNAL, std::string(function) + ": internal error");
  }
  return fallback;
}

}  // namespace somod::c
