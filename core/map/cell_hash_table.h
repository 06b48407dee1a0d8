#pragma once

#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace wsdf {

/// A scratch map from cell indices to small values for one scan's worth of work (at most a few ten thousand
/// cells): open addressing with linear probing in one flat array that is kept between uses, so a scan costs
/// no allocation once the table has grown. `Reset` before each use. Not thread-safe.
template <typename Value>
class CellHashTable {
 public:
  /// Empties the table and sizes it for up to `expected_entries`.
  void Reset(std::size_t expected_entries) {
    const std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, 2 * expected_entries));
    if (slots_.size() < capacity) slots_.resize(capacity);
    mask_ = capacity - 1;
    for (std::size_t i = 0; i <= mask_; ++i) slots_[i].used = false;
    occupied_.clear();
  }

  /// The value of `cell`, or nullptr.
  const Value* Find(const Eigen::Vector2i& cell) const {
    for (std::size_t i = Hash(cell) & mask_;; i = (i + 1) & mask_) {
      const Slot& slot = slots_[i];
      if (!slot.used) return nullptr;
      if (slot.cell == cell) return &slot.value;
    }
  }

  /// The value of `cell` and true if it was inserted (with `initial`), false if it was there already.
  std::pair<Value*, bool> TryEmplace(const Eigen::Vector2i& cell, const Value& initial) {
    assert(occupied_.size() < (mask_ + 1) / 2 && "Reset with a larger expected_entries");
    for (std::size_t i = Hash(cell) & mask_;; i = (i + 1) & mask_) {
      Slot& slot = slots_[i];
      if (!slot.used) {
        slot = {cell, initial, true};
        occupied_.push_back(i);
        return {&slot.value, true};
      }
      if (slot.cell == cell) return {&slot.value, false};
    }
  }

  /// Calls visit(cell, value) for every entry, in insertion order.
  template <typename Visitor>
  void ForEach(Visitor&& visit) const {
    for (const std::size_t i : occupied_) visit(slots_[i].cell, slots_[i].value);
  }

  std::size_t size() const { return occupied_.size(); }

 private:
  struct Slot {
    Eigen::Vector2i cell = Eigen::Vector2i::Zero();
    Value value{};
    bool used = false;
  };

  static std::size_t Hash(const Eigen::Vector2i& cell) {
    const auto x = static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell.x()));
    const auto y = static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell.y()));
    return static_cast<std::size_t>(((x << 32) | y) * 0x9E3779B97F4A7C15ull >> 20);
  }

  std::vector<Slot> slots_;
  std::vector<std::size_t> occupied_;
  std::size_t mask_ = 0;
};

}  // namespace wsdf
