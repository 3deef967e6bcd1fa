#include "cli_common.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>

#include "somod/runtime/compile.h"

namespace somod::cli {

const formats::PostureLibrary& postureLibrary() {
  static const bool reported = [] {
    formats::Diagnostics d;
    runtime::defaultPostures(&d);
    printDiagnostics(d);
    return true;
  }();
  (void)reported;
  return runtime::defaultPostures();
}

FileKind kindOf(const std::string& path) {
  auto ends = [&](const std::string& suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends(".smobj")) return FileKind::Object;
  if (ends(".world.json")) return FileKind::World;
  if (ends(".mission")) return FileKind::Mission;
  return FileKind::Unknown;
}

void printDiagnostics(const formats::Diagnostics& diagnostics) {
  for (const formats::Diagnostic& d : diagnostics.items())
    std::cerr << formats::formatDiagnostic(d) << "\n";
}

bool unreadable(const formats::Diagnostics& diagnostics) {
  for (const formats::Diagnostic& d : diagnostics.items())
    if (d.code == "unreadable") return true;
  return false;
}

namespace {

std::string number(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

// A check of a number against `fits`; `bounds` completes "expected UNIT ...".
CLI::Validator numberCheck(const std::string& unit, const std::string& bounds,
                           const std::function<bool(double)>& fits) {
  return CLI::Validator(
      [=](const std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        const bool parsed = !text.empty() && end == text.c_str() + text.size() && errno == 0;
        if (parsed && std::isfinite(v) && fits(v)) return "";
        return "expected " + unit + " " + bounds + ", got '" + text + "'";
      },
      unit + " " + bounds);
}

}  // namespace

CLI::Validator within(double lo, double hi, const std::string& unit) {
  return numberCheck(unit, "from " + number(lo) + " to " + number(hi),
                     [=](double v) { return v >= lo && v <= hi; });
}

CLI::Validator above(double lo, const std::string& unit) {
  return numberCheck(unit, "above " + number(lo), [=](double v) { return v > lo; });
}

CLI::Validator atLeast(double lo, const std::string& unit) {
  return numberCheck(unit, number(lo) + " or more", [=](double v) { return v >= lo; });
}

std::shared_ptr<const runtime::Model> compileToRun(const std::string& world) {
  runtime::CompileResult compiled = runtime::compileWorldFile(world);
  printDiagnostics(compiled.diagnostics);
  if (!compiled.ok()) {
    std::cerr << world << ": cannot run the world: fix the errors above\n";
    return nullptr;
  }
  return compiled.model;
}

}  // namespace somod::cli
