#pragma once

// Where results go: a file or standard output, written with write(2) so that
// every failure (a full disk, a closed pipe) is seen and reported. A file is
// a ReplacementFile, renamed into place by Finish(); what it holds is always
// whole lines: a write that fails part way is cut back to the last whole line.

#include <sys/types.h>

#include <cstddef>
#include <string>
#include <string_view>

#include "runtime/output/replacement_file.h"

namespace cdpm::runtime {

class OutputSink {
 public:
  OutputSink() = default;  // standard output

  // Whether `path` can be written, without creating or changing it; the
  // refusal (its object `what`) otherwise.
  static MaybeRefusal CheckWritable(const std::string& path, const std::string& what = "results");

  // Opens a replacement for `path`; the refusal (its object "results") otherwise.
  MaybeRefusal Open(const std::string& path);

  // Writes `lines` (whole lines); false (with error()) when the system refuses.
  // A file then keeps the whole lines of `lines` that fitted, and no part of another.
  bool Write(std::string_view lines);

  // Writes the last line `note` after a failed Write: when the disk has no
  // room for it, the last lines of the file (never its first `kept` bytes)
  // are dropped until it fits. False when even that failed.
  bool WriteNote(std::string_view note, std::size_t kept);

  // Renames the file into place; false (with error()) when that fails.
  bool Finish();

  const std::string& description() const { return description_; }  // "'out.csv'" or "standard output"
  const std::string& error() const { return error_; }

 private:
  bool Send(std::string_view bytes, std::size_t& sent);
  void CutTo(off_t size);
  off_t LastLineEndBefore(off_t limit, off_t floor) const;

  ReplacementFile file_;
  int fd_ = 1;
  bool to_file_ = false;
  off_t size_ = 0;      // bytes of whole lines in the file
  off_t accepted_ = 0;  // bytes the file held when a write failed: room that was there
  std::string description_ = "standard output";
  std::string error_;
};

}  // namespace cdpm::runtime
