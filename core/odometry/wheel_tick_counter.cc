#include "core/odometry/wheel_tick_counter.h"

#include <cassert>
#include <cmath>

namespace wsdf::odometry {
namespace {

std::uint64_t CounterMask(unsigned bits) {
  return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

}  // namespace

std::string WheelTickCounterOptions::Validate() const {
  if (counter_bits < 1 || counter_bits > 64) return "counter_bits must be in 1..64";
  if (!std::isfinite(ticks_per_m) || ticks_per_m == 0.0) return "ticks_per_m must be finite and non-zero";
  return {};
}

WheelTickCounter::WheelTickCounter(const WheelTickCounterOptions& options) : options_(options) {
  assert(options_.Validate().empty());
}

std::int64_t WheelTickCounter::SignedStep(std::uint64_t previous, std::uint64_t current, unsigned bits) {
  const std::uint64_t mask = CounterMask(bits);
  const std::uint64_t forward = (current - previous) & mask;
  const std::uint64_t half = bits >= 64 ? (std::uint64_t{1} << 63) : (std::uint64_t{1} << (bits - 1));
  if (forward < half) return static_cast<std::int64_t>(forward);
  // Backward step: -(mask + 1 - forward), computed without overflowing for 64-bit counters.
  const std::uint64_t backward = ((~forward) & mask) + 1;
  return -static_cast<std::int64_t>(backward - 1) - 1;
}

std::optional<double> WheelTickCounter::Update(std::uint64_t raw_ticks) {
  ++stats_.updates;
  if ((raw_ticks & ~CounterMask(options_.counter_bits)) != 0) {
    ++stats_.out_of_range;
    return std::nullopt;
  }
  const std::optional<std::uint64_t> previous = previous_;
  previous_ = raw_ticks;
  if (!previous) return std::nullopt;
  const std::int64_t step = SignedStep(*previous, raw_ticks, options_.counter_bits);
  if (step > 0 && raw_ticks < *previous) ++stats_.wraps_forward;
  if (step < 0 && raw_ticks > *previous) ++stats_.wraps_backward;
  return static_cast<double>(step) / options_.ticks_per_m;
}

}  // namespace wsdf::odometry
