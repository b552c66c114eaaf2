#include "runtime/output/progress_bar.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include <fmt/format.h>

namespace cdpm::runtime {

namespace {

constexpr int kBarWidth = 30;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

void WriteToStderr(const std::string& text) {
  // Progress is best effort: a failed write to the terminal loses one redraw.
  [[maybe_unused]] const ssize_t written = write(2, text.data(), text.size());
}

}  // namespace

bool ProgressBar::Wanted() { return isatty(2) == 1; }

ProgressBar::ProgressBar() {
  const char* no_colour = std::getenv("NO_COLOR");
  const char* term = std::getenv("TERM");
  colour_ = (no_colour == nullptr || no_colour[0] == '\0') && !(term != nullptr && std::strcmp(term, "dumb") == 0);
}

void ProgressBar::OnStart(const ResultLayout&, double stop_time) {
  stop_time_ = stop_time;
  start_ = std::chrono::steady_clock::now();
  last_draw_ = start_;
}

void ProgressBar::OnCycle(const CycleReport& cycle) {
  for (std::size_t steps : cycle.internal_steps) steps_ += steps;
  counts_steps_ = counts_steps_ || !cycle.internal_steps.empty();
  if (cycle.wall_clock - last_draw_ >= kRedrawInterval) Draw(cycle.end_time, cycle.wall_clock);
}

void ProgressBar::Draw(double time, std::chrono::steady_clock::time_point now) {
  last_draw_ = now;
  const double fraction = stop_time_ > 0 ? std::min(1.0, time / stop_time_) : 1.0;
  const int filled = static_cast<int>(fraction * kBarWidth);
  const double elapsed = std::chrono::duration<double>(last_draw_ - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(steps_) / elapsed : 0;
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                          std::string(static_cast<std::size_t>(kBarWidth - filled), '.');
  const std::string coloured = colour_ ? "\033[32m" + bar + "\033[0m" : bar;
  const std::string speed = counts_steps_ ? fmt::format("  {:.3g} steps/s", rate) : "";
  WriteToStderr(fmt::format("\r[{}] {:3.0f}%  t = {:.4g} / {:.4g} s{}\033[K", coloured, 100 * fraction, time,
                            stop_time_, speed));
}

bool ProgressBar::OnEnd(const RunOutcome&) {
  WriteToStderr("\r\033[K");
  return true;
}

}  // namespace cdpm::runtime
