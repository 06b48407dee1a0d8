#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

namespace wsdf::runtime {

/// What a full BoundedQueue does with a new item.
enum class DropPolicy {
  /// The oldest queued item is dropped to make room (a real-time consumer wants the freshest data;
  /// the producer never waits). Used for sensor data into the front-end and scans into the back-end.
  kDropOldest,
  /// The new item is refused (the caller learns it; queued work is never lost). Used for commands.
  kRejectNewest,
};

/// Counters of one BoundedQueue; readable from any thread.
struct QueueCounters {
  std::atomic<std::uint64_t> pushed{0};   ///< Items accepted.
  std::atomic<std::uint64_t> popped{0};   ///< Items taken by the consumer.
  std::atomic<std::uint64_t> dropped{0};  ///< Items lost to the drop policy (oldest dropped or new refused).
  std::atomic<std::uint64_t> high_water{0};  ///< Largest number of items queued at once.
};

/// A fixed-capacity FIFO between two threads (one ring of pre-constructed slots, so steady-state pushes
/// and pops move items instead of allocating). Full: see DropPolicy. Close() wakes the consumer; after it,
/// pushes are refused and pops drain what is left. Thread-safe (any number of producers and consumers).
template <typename T>
class BoundedQueue {
 public:
  BoundedQueue(std::size_t capacity, DropPolicy policy) : slots_(capacity), policy_(policy) {}

  /// Queues `item`; false when it was refused (closed, or full under kRejectNewest).
  bool Push(T&& item) {
    {
      std::lock_guard lock(mutex_);
      if (closed_ || slots_.empty()) {
        counters_.dropped.fetch_add(1, std::memory_order_relaxed);
        return false;
      }
      if (size_ == slots_.size()) {
        counters_.dropped.fetch_add(1, std::memory_order_relaxed);
        if (policy_ == DropPolicy::kRejectNewest) return false;
        head_ = (head_ + 1) % slots_.size();
        --size_;
      }
      slots_[(head_ + size_) % slots_.size()] = std::move(item);
      ++size_;
      counters_.pushed.fetch_add(1, std::memory_order_relaxed);
      if (size_ > counters_.high_water.load(std::memory_order_relaxed))
        counters_.high_water.store(size_, std::memory_order_relaxed);
    }
    ready_.notify_one();
    return true;
  }

  /// Waits up to `timeout` for an item and moves it into `*out`. False on timeout, or when closed and empty.
  template <typename Rep, typename Period>
  bool PopFor(T* out, std::chrono::duration<Rep, Period> timeout) {
    std::unique_lock lock(mutex_);
    if (!ready_.wait_for(lock, timeout, [this] { return size_ > 0 || closed_; })) return false;
    return PopLocked(out);
  }

  /// Takes an item if one is queued.
  bool TryPop(T* out) {
    std::lock_guard lock(mutex_);
    return PopLocked(out);
  }

  /// Refuses further pushes and wakes waiting consumers; queued items can still be popped.
  void Close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return size_;
  }
  std::size_t capacity() const { return slots_.size(); }
  bool closed() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }
  const QueueCounters& counters() const { return counters_; }

 private:
  bool PopLocked(T* out) {
    if (size_ == 0) return false;
    *out = std::move(slots_[head_]);
    head_ = (head_ + 1) % slots_.size();
    --size_;
    counters_.popped.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<T> slots_;
  DropPolicy policy_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  bool closed_ = false;
  QueueCounters counters_;
};

}  // namespace wsdf::runtime
