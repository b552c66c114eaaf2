#pragma once

// Runs a batch of independent tasks on a fixed set of threads: the calling
// thread and `threads - 1` workers that wait between batches. A batch ends
// when every task has run, so tasks of one batch never overlap the next.
//
// A system hands out a batch every synchronisation instant, often every
// tenth of a millisecond, while waking a thread blocked on a condition
// variable costs tens of microseconds on a virtual machine. So a waiting
// thread first spins on the batch counter, yielding the core each time
// round, for kSpinSeconds, and blocks only after that.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cdpm::runtime {

class WorkerPool {
 public:
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // task(0) ... task(count - 1), each once, on any of the threads.
  void Run(std::size_t count, const std::function<void(std::size_t)>& task);

  static constexpr double kSpinSeconds = 200e-6;

 private:
  void Work();
  void Drain();
  // Spins, then blocks, until `done()`; `done` is read under mutex_ once blocking.
  template <typename Done>
  void Await(std::condition_variable& signal, Done done);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::vector<std::thread> workers_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_{0};          // the next task to hand out
  std::atomic<std::size_t> idle_workers_{0};  // workers done with the current batch
  std::atomic<std::uint64_t> batch_{0};
  std::atomic<bool> stopping_{false};
};

}  // namespace cdpm::runtime
