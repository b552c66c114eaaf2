#pragma once

// The results CSV of the CLI contract: `time`, then the layout's columns; one
// row per output instant, each number the shortest decimal that reads back as
// the same double. Rows are
// buffered and flushed in batches (every 64 KiB, and at the first cycle end
// 0.1 s after the previous flush), so a run
// that stops keeps every finished row. A run that fails or is interrupted ends
// its file with a comment line saying so (docs/output.md), so a partial file
// never looks complete; so does a run that a `when` block terminated.

#include <chrono>
#include <string>

#include "runtime/manager/observer.h"
#include "runtime/output/output_sink.h"

namespace cdpm::runtime {

class CsvWriter final : public SimulationObserver {
 public:
  explicit CsvWriter(OutputSink& sink);

  void OnStart(const ResultLayout& layout, double stop_time) override;
  bool OnRow(double time) override;
  void OnCycle(const CycleReport& cycle) override;
  bool OnEnd(const RunOutcome& outcome) override;
  std::string error() const override { return sink_.error(); }

  // The trailing comment of a run that did not complete or was terminated; empty for one that completed.
  static std::string EndNote(const RunOutcome& outcome);

 private:
  void AppendNumber(double value);
  bool Flush();

  OutputSink& sink_;
  const ResultLayout* layout_ = nullptr;
  std::string buffer_;  // whole rows only
  std::size_t header_bytes_ = 0;
  std::chrono::steady_clock::time_point last_flush_;
  bool failed_ = false;
};

// "ALGORITHM failed at t = T: REASON", the words of the CLI contract.
std::string FailureMessage(const IntegrationFailure& failure);

}  // namespace cdpm::runtime
