// Bounded reads and atomic writes of whole files.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "somod/formats/io.h"

namespace somod::formats {

namespace {
Diagnostic fileError(const std::string& path, std::string code, std::string message) {
  Diagnostic d;
  d.code = std::move(code);
  d.file = path;
  d.message = std::move(message);
  return d;
}
}  // namespace

std::optional<std::string> readTextFile(const std::string& path, std::size_t maxBytes,
                                        Diagnostics& diagnostics) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    diagnostics.add(fileError(path, "unreadable", std::string("cannot open: ") + std::strerror(errno)));
    return std::nullopt;
  }
  if (S_ISDIR(info.st_mode)) {
    diagnostics.add(fileError(path, "unreadable", "is a directory, not a file"));
    return std::nullopt;
  }
  if (S_ISREG(info.st_mode) && static_cast<std::size_t>(info.st_size) > maxBytes) {
    diagnostics.add(fileError(path, "too-large",
                              "file is " + std::to_string(info.st_size) +
                                  " bytes, more than the limit of " + std::to_string(maxBytes)));
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.add(fileError(path, "unreadable", std::string("cannot open: ") + std::strerror(errno)));
    return std::nullopt;
  }
  // Read in chunks so that a file growing (or a pipe) cannot exceed the limit either.
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) {
      diagnostics.add(fileError(path, "too-large",
                                "file is larger than the limit of " + std::to_string(maxBytes) +
                                    " bytes"));
      return std::nullopt;
    }
  }
  if (in.bad()) {
    diagnostics.add(fileError(path, "unreadable", "read failed"));
    return std::nullopt;
  }
  return text;
}

Diagnostics writeFileAtomic(const std::string& path, std::string_view text) {
  Diagnostics diagnostics;
  std::string tmpl = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) {
    diagnostics.add(fileError(path, "unwritable",
                              std::string("cannot create a temporary file beside it: ") +
                                  std::strerror(errno)));
    return diagnostics;
  }
  // Keep the permissions of the file being replaced; new files get 0644 less the umask.
  struct stat info {};
  mode_t mode = 0644;
  if (::stat(path.c_str(), &info) == 0) {
    mode = info.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode &= ~mask;
  }
  ::fchmod(fd, mode);
  std::size_t written = 0;
  bool ok = true;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    written += static_cast<std::size_t>(n);
  }
  const int writeErrno = errno;
  if (ok && ::fsync(fd) != 0) ok = false;
  if (::close(fd) != 0) ok = false;
  if (!ok) {
    ::unlink(tmpl.c_str());
    diagnostics.add(fileError(path, "unwritable",
                              std::string("writing failed: ") + std::strerror(writeErrno)));
    return diagnostics;
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int renameErrno = errno;
    ::unlink(tmpl.c_str());
    diagnostics.add(fileError(path, "unwritable",
                              std::string("cannot replace the file: ") + std::strerror(renameErrno)));
  }
  return diagnostics;
}

}  // namespace somod::formats
