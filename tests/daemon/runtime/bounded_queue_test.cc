#include "daemon/runtime/bounded_queue.h"

#include <thread>

#include <gtest/gtest.h>

namespace wsdf::runtime {
namespace {

TEST(BoundedQueueTest, DropOldestKeepsTheNewestItemsAndCountsTheDrops) {
  BoundedQueue<int> queue(3, DropPolicy::kDropOldest);
  for (int i = 1; i <= 5; ++i) EXPECT_TRUE(queue.Push(int{i}));
  EXPECT_EQ(queue.size(), 3u);
  EXPECT_EQ(queue.counters().dropped.load(), 2u);
  EXPECT_EQ(queue.counters().pushed.load(), 5u);
  EXPECT_EQ(queue.counters().high_water.load(), 3u);
  int item = 0;
  for (const int expected : {3, 4, 5}) {
    ASSERT_TRUE(queue.TryPop(&item));
    EXPECT_EQ(item, expected);
  }
  EXPECT_FALSE(queue.TryPop(&item));
  EXPECT_EQ(queue.counters().popped.load(), 3u);
}

TEST(BoundedQueueTest, RejectNewestRefusesWhenFullAndKeepsTheQueuedItems) {
  BoundedQueue<int> queue(2, DropPolicy::kRejectNewest);
  EXPECT_TRUE(queue.Push(1));
  EXPECT_TRUE(queue.Push(2));
  EXPECT_FALSE(queue.Push(3));
  EXPECT_EQ(queue.counters().dropped.load(), 1u);
  int item = 0;
  ASSERT_TRUE(queue.TryPop(&item));
  EXPECT_EQ(item, 1);
}

TEST(BoundedQueueTest, CloseWakesTheConsumerAndTheRestIsDrained) {
  BoundedQueue<int> queue(4, DropPolicy::kDropOldest);
  queue.Push(7);
  queue.Close();
  EXPECT_FALSE(queue.Push(8));
  int item = 0;
  EXPECT_TRUE(queue.PopFor(&item, std::chrono::seconds(1)));
  EXPECT_EQ(item, 7);
  EXPECT_FALSE(queue.PopFor(&item, std::chrono::seconds(10)));  // Returns at once: closed and empty.
}

TEST(BoundedQueueTest, ItemsCrossThreadsInOrder) {
  BoundedQueue<int> queue(1000, DropPolicy::kRejectNewest);
  std::thread producer([&] {
    for (int i = 0; i < 1000; ++i) queue.Push(int{i});
    queue.Close();
  });
  int item = 0, expected = 0;
  while (queue.PopFor(&item, std::chrono::seconds(5))) EXPECT_EQ(item, expected++);
  producer.join();
  EXPECT_EQ(expected, 1000);
}

TEST(BoundedQueueTest, PopForTimesOutOnAnEmptyQueue) {
  BoundedQueue<int> queue(1, DropPolicy::kDropOldest);
  int item = 0;
  EXPECT_FALSE(queue.PopFor(&item, std::chrono::milliseconds(1)));
}

}  // namespace
}  // namespace wsdf::runtime
