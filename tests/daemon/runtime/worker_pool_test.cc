#include "daemon/runtime/worker_pool.h"

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf::runtime {
namespace {

TEST(WorkerPool, RunsEveryJobOnceAndReturnsWhenAllAreDone) {
  WorkerPool pool(3);
  EXPECT_EQ(pool.threads(), 3);
  for (const std::size_t count : {0u, 1u, 2u, 7u, 1000u}) {
    std::vector<std::atomic<int>> calls(count);
    pool.Run(count, [&calls](std::size_t i) { calls[i].fetch_add(1); });
    for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(calls[i].load(), 1) << "job " << i << " of " << count;
  }
}

TEST(WorkerPool, SpreadsJobsOverItsThreads) {
  WorkerPool pool(2);
  std::mutex mutex;
  std::set<std::thread::id> seen;
  std::atomic<int> started{0};
  // Each job waits until both have started, so the two must run on different threads.
  pool.Run(2, [&](std::size_t) {
    started.fetch_add(1);
    while (started.load() < 2) std::this_thread::yield();
    std::lock_guard lock(mutex);
    seen.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(seen.size(), 2u);
}

TEST(WorkerPool, OneThreadRunsOnTheCaller) {
  WorkerPool pool(1);
  std::vector<std::thread::id> ids;
  pool.Run(5, [&ids](std::size_t) { ids.push_back(std::this_thread::get_id()); });
  ASSERT_EQ(ids.size(), 5u);
  for (const std::thread::id& id : ids) EXPECT_EQ(id, std::this_thread::get_id());
}

TEST(WorkerPool, RethrowsAJobsExceptionAfterTheOthersFinish) {
  WorkerPool pool(2);
  std::atomic<int> finished{0};
  EXPECT_THROW(pool.Run(50,
                        [&finished](std::size_t i) {
                          if (i == 17) throw std::runtime_error("job 17");
                          finished.fetch_add(1);
                        }),
               std::runtime_error);
  EXPECT_EQ(finished.load(), 49);
  // The pool still works afterwards.
  std::atomic<int> again{0};
  pool.Run(10, [&again](std::size_t) { again.fetch_add(1); });
  EXPECT_EQ(again.load(), 10);
}

TEST(WorkerPool, ManyShortRunsInARow) {
  WorkerPool pool(2);
  const ParallelFor parallel_for = pool.AsParallelFor();
  std::atomic<long> sum{0};
  for (int run = 0; run < 2000; ++run)
    parallel_for(3, [&sum](std::size_t i) { sum.fetch_add(static_cast<long>(i) + 1); });
  EXPECT_EQ(sum.load(), 2000L * 6);
}

}  // namespace
}  // namespace wsdf::runtime
