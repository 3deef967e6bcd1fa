// Diagnostics handles of the C API, and how reads turn diagnostics into a status.
#include "guard.h"
#include "handles.h"

namespace somod::c {

namespace {

somod_severity toC(formats::Severity s) {
  switch (s) {
    case formats::Severity::Error:
      return SOMOD_SEVERITY_ERROR;
    case formats::Severity::Warning:
      return SOMOD_SEVERITY_WARNING;
    case formats::Severity::Note:
      return SOMOD_SEVERITY_NOTE;
  }
  return SOMOD_SEVERITY_ERROR;
}

}  // namespace

void giveDiagnostics(somod_diagnostics** out, const formats::Diagnostics& diagnostics) {
  if (out == nullptr) return;
  auto handle = std::make_unique<somod_diagnostics>();
  handle->source = diagnostics;
  const std::vector<formats::Diagnostic>& items = handle->source.items();
  handle->formatted.reserve(items.size());  // items point into these strings: no reallocation
  for (const formats::Diagnostic& d : items) {
    handle->formatted.push_back(formats::formatDiagnostic(d));
    somod_diagnostic info{};
    info.severity = toC(d.severity);
    info.code = d.code.c_str();
    info.file = d.file.c_str();
    info.pointer = d.pointer.c_str();
    info.line = d.line;
    info.column = d.column;
    info.message = d.message.c_str();
    info.suggestion = d.suggestion.c_str();
    info.formatted = handle->formatted.back().c_str();
    handle->items.push_back(info);
  }
  *out = handle.release();
}

std::string firstError(const formats::Diagnostics& diagnostics) {
  for (const formats::Diagnostic& d : diagnostics.items())
    if (d.severity == formats::Severity::Error) return formats::formatDiagnostic(d);
  return "";
}

somod_status readStatus(bool produced, const formats::Diagnostics& diagnostics, const char* what) {
  if (produced && !diagnostics.hasErrors()) return SOMOD_OK;
  const std::string first = firstError(diagnostics);
  const std::size_t errors = diagnostics.count(formats::Severity::Error);
  std::string message = first.empty() ? std::string(what) + " could not be read" : first;
  if (errors > 1) message += " (and " + std::to_string(errors - 1) + " more errors)";
  bool io = false;
  for (const formats::Diagnostic& d : diagnostics.items())
    io = io || d.code == "unreadable" || d.code == "unwritable";
  return fail(!produced && io ? SOMOD_ERROR_IO : SOMOD_ERROR_INVALID_INPUT, message);
}

}  // namespace somod::c

using somod::c::guardValue;
using somod::c::missing;

extern "C" {

size_t somod_diagnostics_count(const somod_diagnostics* diagnostics) {
  return guardValue<size_t>(__func__, 0, [&](const char* fn) {
    if (diagnostics == nullptr) return missing<size_t>(fn, "diagnostics");
    return diagnostics->items.size();
  });
}

size_t somod_diagnostics_count_severity(const somod_diagnostics* diagnostics,
                                        somod_severity severity) {
  return guardValue<size_t>(__func__, 0, [&](const char* fn) {
    if (diagnostics == nullptr) return missing<size_t>(fn, "diagnostics");
    size_t n = 0;
    for (const somod_diagnostic& d : diagnostics->items) n += d.severity == severity ? 1 : 0;
    return n;
  });
}

const somod_diagnostic* somod_diagnostics_get(const somod_diagnostics* diagnostics, size_t index) {
  return guardValue<const somod_diagnostic*>(__func__, nullptr, [&](const char* fn) {
    if (diagnostics == nullptr) return missing<const somod_diagnostic*>(fn, "diagnostics");
    return somod::c::itemAt(fn, "diagnostic", diagnostics->items, index);
  });
}

void somod_diagnostics_destroy(somod_diagnostics* diagnostics) {
  delete diagnostics;
}

}  // extern "C"
