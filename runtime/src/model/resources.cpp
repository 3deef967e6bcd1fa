#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "somod/runtime/compile.h"

namespace somod::runtime {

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

const formats::PostureLibrary& defaultPostures(formats::Diagnostics* out) {
  static formats::Diagnostics problems;
  static const formats::PostureLibrary library = [] {
    formats::PostureLibrary lib;
    problems.append(lib.load(resourceDir() + "/gestures/postures.json"));
    if (const char* extra = std::getenv("SOMOD_POSTURES"); extra != nullptr) {
      const std::string list = extra;
      std::size_t start = 0;
      while (start <= list.size()) {
        const std::size_t end = std::min(list.find(':', start), list.size());
        if (end > start) problems.append(lib.load(list.substr(start, end - start)));
        start = end + 1;
      }
    }
    return lib;
  }();
  if (out != nullptr) out->append(problems);
  return library;
}

}  // namespace somod::runtime
