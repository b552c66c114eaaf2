#pragma once

// A file that takes the place of `path` only when it is finished: it is
// written as a temporary file in the same folder (a name cdpm makes, created
// exclusively) and renamed over `path` by Commit(), so that a reader or a
// second run never sees it half written and two runs on one path leave one
// run's whole file. Not committed, the temporary file is removed. A path that
// names a device or a FIFO (/dev/null, /dev/stdout on a pipe) is written
// directly: there is no file to replace.

#include <string>

#include "runtime/refusal/refusal.h"

namespace cdpm::runtime {

class ReplacementFile {
 public:
  ReplacementFile() = default;
  ~ReplacementFile();
  ReplacementFile(const ReplacementFile&) = delete;
  ReplacementFile& operator=(const ReplacementFile&) = delete;

  // Creates the temporary file for `path`; otherwise OutputIsDirectory or
  // OutputSystemRefused (with strerror) for `path`, its object left empty.
  MaybeRefusal Open(const std::string& path);

  int fd() const { return fd_; }
  // Whether fd() is a regular file, which can be truncated.
  bool regular() const { return !temporary_.empty(); }

  // Closes the open file and renames it over the path; OutputSystemRefused
  // otherwise (then nothing is left behind).
  MaybeRefusal Commit();

 private:
  void Discard();

  int fd_ = -1;
  std::string path_;  // as Open was given it, for a refusal
  std::string destination_;
  std::string temporary_;  // empty when the destination is written directly
};

// The folder part of `path` ("." for a bare name).
std::string DirectoryOf(const std::string& path);

}  // namespace cdpm::runtime
