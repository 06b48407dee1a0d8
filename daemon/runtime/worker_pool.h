#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/common/parallel_for.h"

namespace wsdf::runtime {

/// A fixed set of helper threads that run the jobs of core's ParallelFor (core/common/parallel_for.h) with
/// the calling thread: the back-end's batch of loop-closure searches. `threads` counts the caller, so a pool
/// of 2 starts one helper. Jobs are handed out one index at a time (they take milliseconds, so a shared
/// counter balances them); Run() returns when every job has returned and rethrows the first exception a job
/// threw. One Run() at a time (callers are serialised); helpers wait idle between runs.
class WorkerPool {
 public:
  /// `nice` > 0 lowers the helpers' priority as the daemon's back-end thread's (0: as the process).
  explicit WorkerPool(int threads, int nice = 0);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Runs job(0) … job(count − 1) on the caller and the helpers; returns when all have returned.
  void Run(std::size_t count, const std::function<void(std::size_t)>& job);
  /// Run() as a core ParallelFor; the pool must outlive its users.
  ParallelFor AsParallelFor() {
    return [this](std::size_t count, const std::function<void(std::size_t)>& job) { Run(count, job); };
  }
  /// Threads that run jobs, the caller included.
  int threads() const { return static_cast<int>(helpers_.size()) + 1; }

 private:
  void HelperLoop(int nice);
  /// Takes job indices until none is left; records the first exception.
  void Work();

  std::mutex run_mutex_;  // one Run() at a time
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::vector<std::thread> helpers_;
  // The current run, under mutex_.
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t count_ = 0;
  std::size_t next_ = 0;
  std::size_t running_ = 0;  // helpers inside Work() for the current run
  std::uint64_t generation_ = 0;
  std::exception_ptr error_;
  bool stopping_ = false;
};

}  // namespace wsdf::runtime
