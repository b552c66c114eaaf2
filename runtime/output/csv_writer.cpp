#include "runtime/output/csv_writer.h"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <iterator>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace cdpm::runtime {

namespace {

constexpr std::size_t kFlushBytes = 64 * 1024;
constexpr auto kFlushInterval = std::chrono::milliseconds(100);

std::string ShortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return text;
}

// " by SIGTERM", or nothing when the signal is not known.
std::string BySignal(int signal) {
  if (signal <= 0) return {};
  const char* name = sigabbrev_np(signal);
  return name != nullptr ? std::string(" by SIG") + name : " by signal " + std::to_string(signal);
}

}  // namespace

std::string FailureMessage(const IntegrationFailure& failure) {
  return failure.algorithm + " failed at t = " + ShortNumber(failure.time) + ": " + failure.reason;
}

std::string CsvWriter::EndNote(const RunOutcome& outcome) {
  switch (outcome.end) {
    case RunEnd::Completed: return outcome.terminated ? "# run " + TerminationText(*outcome.terminated) + "\n" : "";
    case RunEnd::SolverFailed: return "# run failed: " + FailureMessage(outcome.failure) + "\n";
    case RunEnd::Interrupted:
      return "# run interrupted at t = " + ShortNumber(outcome.time_reached) + BySignal(outcome.signal) + "\n";
    case RunEnd::OutputFailed: return "# run stopped at t = " + ShortNumber(outcome.time_reached) + ": " + outcome.output_error + "\n";
  }
  return {};
}

CsvWriter::CsvWriter(OutputSink& sink) : sink_(sink) { buffer_.reserve(2 * kFlushBytes); }

void CsvWriter::OnStart(const ResultLayout& layout, double) {
  layout_ = &layout;
  buffer_ += "time";
  for (const std::string& name : layout.names) {
    buffer_ += ',';
    buffer_ += name;
  }
  buffer_ += '\n';
  header_bytes_ = buffer_.size();
  Flush();
}

// The shortest decimal that reads back as the same double, as Python's repr
// writes it (an exponent below 1e-4 and from 1e16).
void CsvWriter::AppendNumber(double value) { fmt::format_to(std::back_inserter(buffer_), FMT_COMPILE("{}"), value); }

bool CsvWriter::OnRow(double time) {
  if (failed_) return false;
  AppendNumber(time);
  for (const double* value : layout_->values) {
    buffer_ += ',';
    AppendNumber(*value);
  }
  buffer_ += '\n';
  if (buffer_.size() >= kFlushBytes) return Flush();
  return true;
}

// The clock is read once a cycle, by the manager, not once a row.
void CsvWriter::OnCycle(const CycleReport& cycle) {
  if (!buffer_.empty() && cycle.wall_clock - last_flush_ >= kFlushInterval) Flush();
}

bool CsvWriter::Flush() {
  if (failed_) return false;
  last_flush_ = std::chrono::steady_clock::now();
  const bool written = sink_.Write(buffer_);
  buffer_.clear();
  failed_ = !written;
  return written;
}

// Whatever happened, the file is marked (when the disk has room for that) and renamed into place.
bool CsvWriter::OnEnd(const RunOutcome& outcome) {
  bool written = false;
  if (failed_) {
    sink_.WriteNote(EndNote(outcome), header_bytes_);
  } else {
    buffer_ += EndNote(outcome);
    written = Flush();
    if (!written) {
      RunOutcome stopped;
      stopped.end = RunEnd::OutputFailed;
      stopped.time_reached = outcome.time_reached;
      stopped.output_error = sink_.error();
      sink_.WriteNote(EndNote(stopped), header_bytes_);
    }
  }
  return sink_.Finish() && written;
}

}  // namespace cdpm::runtime
