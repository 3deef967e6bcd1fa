#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "somod/runtime/compile.h"

namespace somod::runtime {

namespace fs = std::filesystem;

namespace {

// PREFIX/share/somod for a binary installed below PREFIX/bin or PREFIX/lib (PREFIX/lib,
// a multiarch PREFIX/lib/TRIPLET, or PREFIX/lib/python3/dist-packages/somod for the Python
// module); empty when there is none.
fs::path installedBeside(const fs::path& binary) {
  std::error_code ec;
  fs::path dir = binary.parent_path();
  for (int up = 0; up < 4 && dir.has_relative_path(); ++up, dir = dir.parent_path()) {
    const fs::path name = dir.filename();
    if (name != "bin" && name != "lib" && name != "lib64") continue;
    const fs::path candidate = dir.parent_path() / "share" / "somod";
    if (fs::is_directory(candidate / "schema", ec)) return candidate;
  }
  return {};
}

// The file this library was loaded from: programs that embed somod (a Python interpreter,
// a C program) find the resources of the prefix the library is installed in.
fs::path libraryFile() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&installedBeside), &info) == 0 ||
      info.dli_fname == nullptr)
    return {};
  std::error_code ec;
  const fs::path file = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : file;
}

}  // namespace

std::string resourceDir() {
  if (const char* env = std::getenv("SOMOD_RESOURCE_DIR"); env != nullptr && *env != '\0')
    return env;
  std::error_code ec;
  if (const fs::path lib = libraryFile(); !lib.empty())
    if (const fs::path dir = installedBeside(lib); !dir.empty()) return dir.string();
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    if (const fs::path dir = installedBeside(exe); !dir.empty()) return dir.string();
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
