// Bounded reads and atomic writes of whole files.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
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
    diagnostics.add(
        fileError(path, "unreadable", std::string("cannot open: ") + std::strerror(errno)));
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
    diagnostics.add(
        fileError(path, "unreadable", std::string("cannot open: ") + std::strerror(errno)));
    return std::nullopt;
  }
  // Read in chunks so that a file growing (or a pipe) cannot exceed the limit either.
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) {
      diagnostics.add(
          fileError(path, "too-large",
                    "file is larger than the limit of " + std::to_string(maxBytes) + " bytes"));
      return std::nullopt;
    }
  }
  if (in.bad()) {
    diagnostics.add(fileError(path, "unreadable", "read failed"));
    return std::nullopt;
  }
  return text;
}

Diagnostics writeFileAtomic(const std::string& requested, std::string_view text) {
  Diagnostics diagnostics;
  // Saving through a symbolic link replaces the file it points to, not the link.
  std::string path = requested;
  char resolved[PATH_MAX];
  struct stat link {};
  if (::lstat(requested.c_str(), &link) == 0 && S_ISLNK(link.st_mode) &&
      ::realpath(requested.c_str(), resolved) != nullptr)
    path = resolved;
  struct stat info {};
  const bool exists = ::stat(path.c_str(), &info) == 0;
  if (exists && !S_ISREG(info.st_mode)) {
    diagnostics.add(fileError(requested, "unwritable", "is not a regular file; nothing written"));
    return diagnostics;
  }
  // A read-only file stays as it is even though its folder would let us replace it.
  if (exists && ::faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) != 0) {
    diagnostics.add(fileError(requested, "unwritable",
                              std::string("the file is read-only (") + std::strerror(errno) +
                                  "); it was left as it was"));
    return diagnostics;
  }
  std::string tmpl = path + ".tmp-XXXXXX";
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) {
    diagnostics.add(fileError(requested, "unwritable",
                              std::string("cannot create a temporary file beside it: ") +
                                  std::strerror(errno) + "; the file was left as it was"));
    return diagnostics;
  }
  // Keep the permissions of the file being replaced; new files get 0644 less the umask.
  mode_t mode = 0644;
  if (exists) {
    mode = info.st_mode & 07777;
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode &= ~mask;
  }
  ::fchmod(fd, mode);
  // A write that fails part way (a full disk, a file size limit) leaves only the temporary
  // file, which is removed: the target is replaced only by a complete, flushed copy.
  std::size_t written = 0;
  int failure = 0;
  while (written < text.size() && failure == 0) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      failure = n < 0 ? errno : ENOSPC;
    else
      written += static_cast<std::size_t>(n);
  }
  if (failure == 0 && ::fsync(fd) != 0) failure = errno;
  if (::close(fd) != 0 && failure == 0) failure = errno;
  if (failure != 0) {
    ::unlink(tmpl.c_str());
    diagnostics.add(fileError(requested, "unwritable",
                              std::string("writing failed after ") + std::to_string(written) +
                                  " of " + std::to_string(text.size()) + " bytes: " +
                                  std::strerror(failure) + "; the file was left as it was"));
    return diagnostics;
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const int renameErrno = errno;
    ::unlink(tmpl.c_str());
    diagnostics.add(fileError(requested, "unwritable",
                              std::string("cannot replace the file: ") +
                                  std::strerror(renameErrno) + "; the file was left as it was"));
    return diagnostics;
  }
  // The rename is durable once the folder is flushed too (best effort: not every file
  // system lets a folder be opened for that).
  const std::string::size_type slash = path.rfind('/');
  const std::string folder = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  return diagnostics;
}

}  // namespace somod::formats
