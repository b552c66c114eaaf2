#include "runtime/system/worker_pool.h"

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

void WorkerPool::Run(std::size_t count, const std::function<void(std::size_t)>& task) {
  if (workers_.empty()) {
    for (std::size_t i = 0; i < count; ++i) task(i);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    task_ = &task;
    count_ = count;
    next_ = 0;
    idle_workers_ = 0;
    ++batch_;
  }
  wake_.notify_all();
  Drain();
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return idle_workers_ == workers_.size(); });
  task_ = nullptr;
}

void WorkerPool::Drain() {
  for (;;) {
    std::size_t i = 0;
    {
      std::lock_guard lock(mutex_);
      if (next_ >= count_) return;
      i = next_++;
    }
    (*task_)(i);
  }
}

void WorkerPool::Work() {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || batch_ != seen; });
      if (stopping_) return;
      seen = batch_;
    }
    Drain();
    {
      std::lock_guard lock(mutex_);
      ++idle_workers_;
    }
    idle_.notify_one();
  }
}

}  // namespace cdpm::runtime
