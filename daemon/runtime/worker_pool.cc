#include "daemon/runtime/worker_pool.h"

#include <cassert>

#include "daemon/runtime/realtime_setup.h"

namespace wsdf::runtime {

WorkerPool::WorkerPool(int threads, int nice) {
  assert(threads >= 1);
  for (int i = 1; i < threads; ++i) helpers_.emplace_back([this, nice] { HelperLoop(nice); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& helper : helpers_) helper.join();
}

void WorkerPool::Run(std::size_t count, const std::function<void(std::size_t)>& job) {
  if (count == 0) return;
  std::lock_guard run_lock(run_mutex_);
  {
    std::lock_guard lock(mutex_);
    job_ = &job;
    count_ = count;
    next_ = 0;
    error_ = nullptr;
    ++generation_;
  }
  if (count > 1) wake_.notify_all();
  Work();
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    // Every index is taken; wait for the helpers still running a job of this run.
    done_.wait(lock, [this] { return running_ == 0; });
    job_ = nullptr;
    error = error_;
  }
  if (error) std::rethrow_exception(error);
}

void WorkerPool::HelperLoop(int nice) {
  // Best effort: a helper that cannot lower its priority runs at the process's.
  if (nice > 0) (void)LowerCurrentThreadPriority(nice);
  std::uint64_t seen = 0;
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this, seen] { return stopping_ || (generation_ != seen && job_ != nullptr); });
    if (stopping_) return;
    seen = generation_;
    ++running_;
    lock.unlock();
    Work();
    lock.lock();
    if (--running_ == 0) done_.notify_all();
  }
}

void WorkerPool::Work() {
  while (true) {
    std::size_t index = 0;
    const std::function<void(std::size_t)>* job = nullptr;
    {
      std::lock_guard lock(mutex_);
      if (job_ == nullptr || next_ >= count_) return;
      index = next_++;
      job = job_;
    }
    try {
      (*job)(index);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

}  // namespace wsdf::runtime
