#pragma once

// Results of some columns only (`--vars`): an observer that hands another
// the layout restricted to the chosen columns, in the order chosen, and
// forwards everything else unchanged.

#include <cstddef>
#include <string>
#include <vector>

#include "runtime/manager/observer.h"

namespace cdpm::runtime {

class SelectedColumns final : public SimulationObserver {
 public:
  // `columns`: indices into the layout OnStart receives.
  SelectedColumns(SimulationObserver& inner, std::vector<std::size_t> columns);

  void OnStart(const ResultLayout& layout, double stop_time) override;
  bool OnRow(double time) override { return inner_.OnRow(time); }
  void OnCycle(const CycleReport& cycle) override { inner_.OnCycle(cycle); }
  bool OnEnd(const RunOutcome& outcome) override { return inner_.OnEnd(outcome); }
  std::string error() const override { return inner_.error(); }

 private:
  SimulationObserver& inner_;
  std::vector<std::size_t> columns_;
  ResultLayout selected_;
};

// Whether `text` matches `pattern`, whose '*' stands for any run of
// characters (`T[*]`, `pend.*`); every other character for itself.
bool MatchesColumnPattern(const std::string& pattern, const std::string& text);

}  // namespace cdpm::runtime
