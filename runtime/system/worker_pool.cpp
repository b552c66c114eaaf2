#include "runtime/system/worker_pool.h"

#include <chrono>

namespace cdpm::runtime {

WorkerPool::WorkerPool(unsigned threads) {
  for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { Work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

template <typename Done>
void WorkerPool::Await(std::condition_variable& signal, Done done) {
  const auto spin_end =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(kSpinSeconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() >= spin_end) {
      std::unique_lock lock(mutex_);
      signal.wait(lock, done);
      return;
    }
    std::this_thread::yield();
  }
}

void WorkerPool::Run(std::size_t count, const std::function<void(std::size_t)>& task) {
  if (workers_.empty()) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  {
    // Under the mutex, so that a worker about to block cannot miss the batch.
    std::lock_guard lock(mutex_);
    task_ = &task;
    count_ = count;
    next_.store(0);
    idle_workers_.store(0);
    batch_.fetch_add(1);
  }
  wake_.notify_all();
  Drain();
  Await(idle_, [this] { return idle_workers_.load() == workers_.size(); });
  task_ = nullptr;
}

void WorkerPool::Drain() {
  for (std::size_t i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) (*task_)(i);
}

void WorkerPool::Work() {
  std::uint64_t seen = 0;
  for (;;) {
    Await(wake_, [&] { return stopping_.load() || batch_.load() != seen; });
    if (stopping_.load()) return;
    seen = batch_.load();
    Drain();
    {
      std::lock_guard lock(mutex_);
      idle_workers_.fetch_add(1);
    }
    idle_.notify_one();
  }
}

}  // namespace cdpm::runtime
