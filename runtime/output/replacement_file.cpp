#include "runtime/output/replacement_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

#include "cdpm/check.h"

namespace cdpm::runtime {

namespace {

// Long enough to recognise the destination among leftovers of a killed run,
// short enough that the temporary name stays under NAME_MAX.
constexpr std::size_t kNameKept = 100;

std::string BaseOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

Refusal SystemRefused(const std::string& path) {
  return {.kind = RefusalKind::OutputSystemRefused, .subject = path, .reason = std::strerror(errno)};
}

mode_t CreationMode() {
  const mode_t mask = umask(0);
  umask(mask);
  return 0644 & ~mask;
}

}  // namespace

std::string DirectoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

ReplacementFile::~ReplacementFile() { Discard(); }

void ReplacementFile::Discard() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  if (!temporary_.empty()) unlink(temporary_.c_str());
  temporary_.clear();
}

MaybeRefusal ReplacementFile::Open(const std::string& path) {
  Discard();
  path_ = path;
  destination_ = path;
  mode_t mode = CreationMode();
  struct stat info{};
  if (stat(path.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) return Refusal{.kind = RefusalKind::OutputIsDirectory, .subject = path};
    if (!S_ISREG(info.st_mode)) {
      fd_ = open(path.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd_ < 0) return SystemRefused(path);
      return {};
    }
    // A symbolic link is followed: the file it names is replaced, not the link.
    char resolved[PATH_MAX];
    if (realpath(path.c_str(), resolved) == nullptr) return SystemRefused(path);
    destination_ = resolved;
    mode = info.st_mode & 07777;
  }
  std::string name = DirectoryOf(destination_) + "/." + BaseOf(destination_).substr(0, kNameKept) + ".cdpm-XXXXXX";
  const int fd = mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) return SystemRefused(path);
  fd_ = fd;
  temporary_ = name;
  if (fchmod(fd_, mode) != 0) {
    const Refusal refusal = SystemRefused(path);
    Discard();
    return refusal;
  }
  return {};
}

MaybeRefusal ReplacementFile::Commit() {
  CDPM_CHECK(fd_ >= 0, "a replacement file is committed that is not open");
  const int closed = close(fd_);
  fd_ = -1;
  if (closed != 0) {
    const Refusal refusal = SystemRefused(path_);
    Discard();
    return refusal;
  }
  if (temporary_.empty()) return {};
  if (rename(temporary_.c_str(), destination_.c_str()) != 0) {
    const Refusal refusal = SystemRefused(path_);
    Discard();
    return refusal;
  }
  temporary_.clear();
  return {};
}

}  // namespace cdpm::runtime
