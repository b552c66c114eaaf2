#pragma once

// `--plot FILE.svg|.png`: keeps the chosen columns of every row and, at the
// end of the run, has gnuplot draw them against time. No path reaches the
// gnuplot script: the script (with the rows as a datablock) is gnuplot's
// standard input, read from an unnamed temporary file, and the plot is its
// standard output, a ReplacementFile renamed over FILE when gnuplot succeeds.

#include <cstddef>
#include <string>
#include <vector>

#include "runtime/manager/observer.h"

namespace cdpm::runtime {

class PlotWriter final : public SimulationObserver {
 public:
  // `columns` index the layout's columns; empty: all of them.
  PlotWriter(std::string path, std::vector<std::size_t> columns);

  // The error for a plot file name that is neither .svg nor .png.
  static std::string CheckFileName(const std::string& path);

  void OnStart(const ResultLayout& layout, double stop_time) override;
  bool OnRow(double time) override;
  bool OnEnd(const RunOutcome& outcome) override;
  std::string error() const override { return error_; }

 private:
  std::string Script() const;

  std::string path_;
  std::vector<std::size_t> columns_;
  const ResultLayout* layout_ = nullptr;
  std::vector<double> rows_;  // time and the chosen columns, row after row
  std::string error_;
};

}  // namespace cdpm::runtime
