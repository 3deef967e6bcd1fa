// Injected faults for the saving tests: a file size limit (a write that fails part way), a
// small full tmpfs (a full disk), and acting as an unprivileged user (so that read-only
// files and folders are read-only even when the tests run as root).
#pragma once

#include <sys/resource.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QString>

#include <csignal>

namespace somod::modeler::test {

/// While alive, files this process writes cannot grow beyond `bytes` (writes fail with
/// EFBIG instead of the process being killed by SIGXFSZ).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*previous_)(int) = SIG_DFL;
};

/// While alive, the process acts (effective uid and gid) as nobody when it runs as root;
/// otherwise it does nothing (an ordinary user already meets permissions).
class AsUnprivileged {
 public:
  AsUnprivileged() {
    if (::geteuid() != 0) return;
    active_ = ::setegid(65534) == 0 && ::seteuid(65534) == 0;
  }
  ~AsUnprivileged() {
    if (!active_) return;
    if (::seteuid(0) != 0 || ::setegid(0) != 0) std::abort();
  }
  AsUnprivileged(const AsUnprivileged&) = delete;
  AsUnprivileged& operator=(const AsUnprivileged&) = delete;

 private:
  bool active_ = false;
};

/// A small tmpfs mounted on a folder for the life of the object (needs root and the right to
/// mount; mounted() says whether it worked).
class SmallDisk {
 public:
  SmallDisk(const QString& folder, int kibibytes) : folder_(folder) {
    QDir().mkpath(folder);
    mounted_ =
        ::geteuid() == 0 &&
        QProcess::execute("mount", {"-t", "tmpfs", "-o", QStringLiteral("size=%1k").arg(kibibytes),
                                    "tmpfs", folder}) == 0;
  }
  ~SmallDisk() {
    if (mounted_) QProcess::execute("umount", {"-l", folder_});
  }
  bool mounted() const { return mounted_; }
  /// Fills the free space with a file; true when the disk is then full.
  bool fill() const {
    QFile filler(folder_ + "/filler");
    if (!filler.open(QIODevice::WriteOnly)) return false;
    const QByteArray block(4096, 'x');
    while (filler.write(block) == block.size() && filler.flush()) {
    }
    return true;
  }
  void makeRoom() const { QFile::remove(folder_ + "/filler"); }

 private:
  QString folder_;
  bool mounted_ = false;
};

}  // namespace somod::modeler::test
