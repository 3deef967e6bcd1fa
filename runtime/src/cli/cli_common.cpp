#include "cli_common.h"

#include <iostream>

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
