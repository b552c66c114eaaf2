#pragma once

// Paces cycles to the wall clock, one every 1/fs. A cycle that finishes after
// its deadline has overrun (CDPSim's NotRealTime); the schedule then restarts
// from now rather than rushing to catch up. The sleep ends at once when the
// run is interrupted: it waits on the interrupt's descriptor (a self-pipe the
// signal handler writes to), whichever thread the signal was delivered to.

#include <chrono>
#include <csignal>

namespace cdpm::runtime {

class RealtimePacer {
 public:
  // `interrupt_flag` and `interrupt_fd` may be null and -1.
  RealtimePacer(double period_seconds, const volatile std::sig_atomic_t* interrupt_flag, int interrupt_fd);

  // Sleeps until the current cycle's deadline, or until the run is
  // interrupted; false when the deadline had already passed.
  bool WaitForCycleEnd();

 private:
  bool Interrupted() const { return interrupt_flag_ != nullptr && *interrupt_flag_ != 0; }

  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point deadline_;
  const volatile std::sig_atomic_t* interrupt_flag_;
  int interrupt_fd_;
};

}  // namespace cdpm::runtime
