#pragma once

// What crosses between the ranks of a system besides routed values: rows,
// outcomes, statistics and refusals, as bytes (GatherBytes). Numbers are
// copied as they are in memory: every rank runs on the same kind of machine.

#include <cstdint>
#include <string>
#include <string_view>

#include "runtime/manager/observer.h"
#include "runtime/manager/run_statistics.h"
#include "runtime/refusal/refusal.h"

namespace cdpm::runtime::wire {

class Writer {
 public:
  void Number(double value);
  void Count(std::uint64_t value);
  void Text(std::string_view text);
  void Outcome(const RunOutcome& outcome);
  void Statistics(const RunStatistics& statistics);
  void RefusalOf(const Refusal& refusal);
  const std::string& bytes() const { return bytes_; }
  std::string& bytes() { return bytes_; }

 private:
  void Raw(const void* data, std::size_t size);
  std::string bytes_;
};

// Reads what a Writer wrote, in the same order; malformed bytes are a bug.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  double Number();
  std::uint64_t Count();
  std::string Text();
  RunOutcome Outcome();
  RunStatistics Statistics();
  Refusal RefusalOf();
  bool done() const { return offset_ == bytes_.size(); }

 private:
  void Raw(void* data, std::size_t size);
  std::string_view bytes_;
  std::size_t offset_ = 0;
};

}  // namespace cdpm::runtime::wire
