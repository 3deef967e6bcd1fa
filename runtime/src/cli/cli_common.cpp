#include "cli_common.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace somod::cli {

namespace fs = std::filesystem;

std::string resourceDir() {
  if (const char* env = std::getenv("SOMOD_RESOURCE_DIR"); env != nullptr && *env != '\0')
    return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "somod";
    if (fs::is_directory(installed / "schema", ec)) return installed.string();
  }
  if (fs::is_directory(fs::path(SOMOD_SOURCE_RESOURCE_DIR) / "schema", ec))
    return SOMOD_SOURCE_RESOURCE_DIR;
  return SOMOD_INSTALL_RESOURCE_DIR;
}

const formats::PostureLibrary& postureLibrary() {
  static const formats::PostureLibrary library = [] {
    formats::PostureLibrary lib;
    formats::Diagnostics d = lib.load(resourceDir() + "/gestures/postures.json");
    if (const char* extra = std::getenv("SOMOD_POSTURES"); extra != nullptr) {
      std::string list = extra;
      std::size_t start = 0;
      while (start <= list.size()) {
        const std::size_t end = std::min(list.find(':', start), list.size());
        if (end > start) d.append(lib.load(list.substr(start, end - start)));
        start = end + 1;
      }
    }
    printDiagnostics(d);
    return lib;
  }();
  return library;
}

FileKind kindOf(const std::string& path) {
  auto ends = [&](const std::string& suffix) {
    return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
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

}  // namespace somod::cli
