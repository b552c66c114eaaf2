#pragma once

// Runs a batch of independent tasks on a fixed set of threads: the calling
// thread and `threads - 1` workers that wait between batches. A batch ends
// when every task has run, so tasks of one batch never overlap the next.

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

 private:
  void Work();
  void Drain();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::vector<std::thread> workers_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0;
  std::size_t next_ = 0;         // the next task to hand out
  std::size_t idle_workers_ = 0;  // workers done with the current batch
  std::uint64_t batch_ = 0;
  bool stopping_ = false;
};

}  // namespace cdpm::runtime
