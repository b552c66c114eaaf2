#include "runtime/output/output_sink.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

namespace cdpm::runtime {

namespace {

constexpr off_t kSearchChunk = 64 * 1024;
constexpr int kNoteAttempts = 4;

std::string Quoted(const std::string& path) { return "'" + path + "'"; }

}  // namespace

MaybeRefusal OutputSink::CheckWritable(const std::string& path, const std::string& what) {
  const auto refuse = [&](RefusalKind kind, std::string folder = "", std::string reason = "") {
    return Refusal{.kind = kind, .subject = path, .object = what, .folder = std::move(folder), .reason = std::move(reason)};
  };
  if (path.empty()) return refuse(RefusalKind::OutputNameEmpty);
  struct stat info{};
  const bool exists = stat(path.c_str(), &info) == 0;
  if (exists) {
    if (S_ISDIR(info.st_mode)) return refuse(RefusalKind::OutputIsDirectory);
    if (access(path.c_str(), W_OK) != 0) return refuse(RefusalKind::OutputSystemRefused, "", std::strerror(errno));
    if (!S_ISREG(info.st_mode)) return {};  // a device or FIFO is written in place
  } else if (errno != ENOENT) {
    return refuse(RefusalKind::OutputSystemRefused, "", std::strerror(errno));
  }
  // A file is written as a temporary file beside it, then renamed: its folder must take new files.
  const std::string directory = DirectoryOf(path);
  if (stat(directory.c_str(), &info) != 0) {
    if (errno == ENOENT) return refuse(RefusalKind::OutputFolderMissing, directory);
    return refuse(RefusalKind::OutputFolderRefused, directory, std::strerror(errno));
  }
  if (!S_ISDIR(info.st_mode)) return refuse(RefusalKind::OutputFolderNotFolder, directory);
  if (access(directory.c_str(), W_OK | X_OK) != 0) {
    return refuse(RefusalKind::OutputFolderRefused, directory, std::strerror(errno));
  }
  return {};
}

MaybeRefusal OutputSink::Open(const std::string& path) {
  if (MaybeRefusal refusal = file_.Open(path)) {
    refusal->object = "results";
    return refusal;
  }
  fd_ = file_.fd();
  to_file_ = true;
  size_ = 0;
  description_ = Quoted(path);
  return {};
}

bool OutputSink::Send(std::string_view bytes, std::size_t& sent) {
  sent = 0;
  while (sent < bytes.size()) {
    const ssize_t written = write(fd_, bytes.data() + sent, bytes.size() - sent);
    if (written < 0) {
      if (errno == EINTR) continue;
      error_ = "cannot write results to " + description_ + ": " + std::strerror(errno);
      return false;
    }
    sent += static_cast<std::size_t>(written);
  }
  return true;
}

void OutputSink::CutTo(off_t size) {
  if (ftruncate(fd_, size) == 0 && lseek(fd_, size, SEEK_SET) == size) size_ = size;
}

bool OutputSink::Write(std::string_view lines) {
  std::size_t sent = 0;
  if (Send(lines, sent)) {
    size_ += static_cast<off_t>(sent);
    return true;
  }
  if (!file_.regular()) return false;
  accepted_ = size_ + static_cast<off_t>(sent);
  const std::size_t line_end = lines.substr(0, sent).find_last_of('\n');
  CutTo(size_ + (line_end == std::string_view::npos ? 0 : static_cast<off_t>(line_end + 1)));
  return false;
}

// The end of the last whole line that ends at or before `limit`, by reading
// the file back; `floor` when none ends between it and `limit`.
off_t OutputSink::LastLineEndBefore(off_t limit, off_t floor) const {
  std::vector<char> chunk;
  off_t end = limit;
  while (end > floor) {
    const off_t begin = std::max(floor, end - kSearchChunk);
    chunk.resize(static_cast<std::size_t>(end - begin));
    if (pread(fd_, chunk.data(), chunk.size(), begin) != static_cast<ssize_t>(chunk.size())) return floor;
    for (std::size_t i = chunk.size(); i > 0; --i) {
      if (chunk[i - 1] == '\n') return begin + static_cast<off_t>(i);
    }
    end = begin;
  }
  return floor;
}

bool OutputSink::WriteNote(std::string_view note, std::size_t kept) {
  const std::string write_error = error_;
  const off_t floor = std::min(size_, static_cast<off_t>(kept));
  // The room the disk gave before it filled up, less the note, is where the lines must end;
  // each further attempt gives up one more block.
  const off_t room = std::max(accepted_, size_);
  for (int attempt = 0; attempt < kNoteAttempts; ++attempt) {
    std::size_t sent = 0;
    if (Send(note, sent)) {
      size_ += static_cast<off_t>(sent);
      error_ = write_error;
      return true;
    }
    if (!file_.regular()) break;
    CutTo(size_);
    if (size_ <= floor) break;
    struct stat info{};
    const off_t block = fstat(fd_, &info) == 0 && info.st_blksize > 0 ? info.st_blksize : 4096;
    const off_t limit = std::min(size_, room - static_cast<off_t>(note.size()) - attempt * block);
    CutTo(LastLineEndBefore(std::max(limit, floor), floor));
  }
  error_ = write_error;
  return false;
}

bool OutputSink::Finish() {
  if (!to_file_) return true;
  to_file_ = false;
  if (MaybeRefusal refusal = file_.Commit()) {
    if (error_.empty()) error_ = "cannot write results to " + description_ + ": " + refusal->reason;
    return false;
  }
  return true;
}

}  // namespace cdpm::runtime
