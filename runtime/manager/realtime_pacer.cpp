#include "runtime/manager/realtime_pacer.h"

#include <poll.h>

#include <cerrno>
#include <ctime>

namespace cdpm::runtime {

namespace {

// Without an interrupt descriptor the flag is still looked at this often.
constexpr auto kLongestSleep = std::chrono::milliseconds(100);

timespec ToTimespec(std::chrono::steady_clock::duration duration) {
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(duration);
  return {static_cast<time_t>(seconds.count()),
          static_cast<long>(std::chrono::duration_cast<std::chrono::nanoseconds>(duration - seconds).count())};
}

}  // namespace

RealtimePacer::RealtimePacer(double period_seconds, const volatile std::sig_atomic_t* interrupt_flag, int interrupt_fd)
    : period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(period_seconds))),
      deadline_(std::chrono::steady_clock::now() + period_),
      interrupt_flag_(interrupt_flag),
      interrupt_fd_(interrupt_fd) {}

bool RealtimePacer::WaitForCycleEnd() {
  auto now = std::chrono::steady_clock::now();
  if (now > deadline_) {
    deadline_ = now + period_;
    return false;
  }
  while (now < deadline_ && !Interrupted()) {
    auto remaining = deadline_ - now;
    if (interrupt_fd_ < 0 && remaining > kLongestSleep) remaining = kLongestSleep;
    const timespec timeout = ToTimespec(remaining);
    pollfd wake{interrupt_fd_, POLLIN, 0};
    // A signal handled here ends the wait with EINTR; one handled on another
    // thread makes the descriptor readable.
    if (ppoll(interrupt_fd_ < 0 ? nullptr : &wake, interrupt_fd_ < 0 ? 0 : 1, &timeout, nullptr) > 0) break;
    now = std::chrono::steady_clock::now();
  }
  deadline_ += period_;
  return true;
}

}  // namespace cdpm::runtime
