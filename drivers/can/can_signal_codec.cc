#include "drivers/can/can_signal_codec.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

namespace wsdf::can {
namespace {

/// The bit after `position` going from MSB toward LSB of a big-endian signal.
unsigned NextBigEndianBit(unsigned position) { return position % 8 == 0 ? position + 15 : position - 1; }

bool BitAt(std::span<const std::uint8_t> payload, unsigned position) {
  return ((static_cast<unsigned>(payload[position / 8]) >> (position % 8)) & 1u) != 0;
}

void SetBit(std::span<std::uint8_t> payload, unsigned position, bool value) {
  const auto mask = static_cast<std::uint8_t>(1u << (position % 8));
  payload[position / 8] =
      static_cast<std::uint8_t>(value ? payload[position / 8] | mask : payload[position / 8] & ~mask);
}

std::uint64_t LowMask(unsigned bits) {
  return bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
}

}  // namespace

bool SignalFits(unsigned start_bit, unsigned length_bits, ByteOrder order, std::size_t payload_length) {
  if (length_bits < 1 || length_bits > 64) return false;
  const std::size_t total_bits = payload_length * 8;
  if (start_bit >= total_bits) return false;
  if (order == ByteOrder::kLittleEndian) return start_bit + length_bits <= total_bits;
  // Big-endian: the LSB lies (length - 1) steps along the sawtooth; bytes only grow along it.
  unsigned position = start_bit;
  for (unsigned i = 1; i < length_bits; ++i) position = NextBigEndianBit(position);
  return position < total_bits;
}

std::uint64_t ExtractRaw(std::span<const std::uint8_t> payload, const CanSignal& signal) {
  assert(SignalFits(signal.start_bit, signal.length_bits, signal.byte_order, payload.size()));
  std::uint64_t raw = 0;
  if (signal.byte_order == ByteOrder::kLittleEndian) {
    for (unsigned i = 0; i < signal.length_bits; ++i) {
      if (BitAt(payload, signal.start_bit + i)) raw |= std::uint64_t{1} << i;
    }
    return raw;
  }
  unsigned position = signal.start_bit;
  for (unsigned i = 0; i < signal.length_bits; ++i, position = NextBigEndianBit(position)) {
    raw = (raw << 1) | (BitAt(payload, position) ? 1u : 0u);
  }
  return raw;
}

void InsertRaw(std::span<std::uint8_t> payload, const CanSignal& signal, std::uint64_t raw) {
  assert(SignalFits(signal.start_bit, signal.length_bits, signal.byte_order, payload.size()));
  if (signal.byte_order == ByteOrder::kLittleEndian) {
    for (unsigned i = 0; i < signal.length_bits; ++i)
      SetBit(payload, signal.start_bit + i, ((raw >> i) & 1u) != 0);
    return;
  }
  unsigned position = signal.start_bit;
  for (unsigned i = signal.length_bits; i-- > 0; position = NextBigEndianBit(position)) {
    SetBit(payload, position, ((raw >> i) & 1u) != 0);
  }
}

double RawToPhysical(const CanSignal& signal, std::uint64_t raw) {
  raw &= LowMask(signal.length_bits);
  double value = 0.0;
  const bool negative = signal.is_signed && ((raw >> (signal.length_bits - 1)) & 1u) != 0;
  if (negative) {
    // Two's complement: value = -(2^n - raw), computed as -(~raw & mask) - 1 without overflow.
    value = -static_cast<double>((~raw) & LowMask(signal.length_bits)) - 1.0;
  } else {
    value = static_cast<double>(raw);
  }
  return value * signal.factor + signal.offset;
}

namespace {

/// The smallest and largest raw counts of a signal, as doubles (exact for n <= 53; conservative beyond).
std::pair<double, double> CountRange(const CanSignal& signal) {
  const int n = static_cast<int>(signal.length_bits);
  if (signal.is_signed) return {-std::ldexp(1.0, n - 1), std::ldexp(1.0, n - 1) - 1.0};
  return {0.0, std::ldexp(1.0, n) - 1.0};
}

std::uint64_t CountToRaw(const CanSignal& signal, double count) {
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(count)) & LowMask(signal.length_bits);
}

constexpr double kMaxExactCount = 9.2e18;  // Below 2^63: the count converts to int64 without overflow.

}  // namespace

std::optional<std::uint64_t> PhysicalToRaw(const CanSignal& signal, double physical) {
  if (!std::isfinite(physical)) return std::nullopt;
  const double count = std::nearbyint((physical - signal.offset) / signal.factor);
  const auto [min_count, max_count] = CountRange(signal);
  if (!(count >= min_count && count <= max_count) || std::abs(count) >= kMaxExactCount) return std::nullopt;
  return CountToRaw(signal, count);
}

std::optional<std::uint64_t> PhysicalToRawSaturating(const CanSignal& signal, double physical,
                                                     bool* saturated) {
  if (!std::isfinite(physical)) return std::nullopt;
  const double count = std::nearbyint((physical - signal.offset) / signal.factor);
  auto [min_count, max_count] = CountRange(signal);
  min_count = std::max(min_count, -kMaxExactCount);
  max_count = std::min(max_count, kMaxExactCount);
  if (count < min_count || count > max_count) *saturated = true;  // Also for ±inf after the division.
  return CountToRaw(signal, std::clamp(count, min_count, max_count));
}

}  // namespace wsdf::can
