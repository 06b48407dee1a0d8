#include "drivers/can/can_signal_codec.h"

#include <cassert>
#include <cmath>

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

std::optional<std::uint64_t> PhysicalToRaw(const CanSignal& signal, double physical) {
  if (!std::isfinite(physical)) return std::nullopt;
  const double count = std::nearbyint((physical - signal.offset) / signal.factor);
  const unsigned n = signal.length_bits;
  // Bounds of the representable counts as doubles (exact for n <= 53; conservative beyond).
  const double max_count = signal.is_signed ? std::ldexp(1.0, static_cast<int>(n) - 1) - 1.0
                                            : std::ldexp(1.0, static_cast<int>(n)) - 1.0;
  const double min_count = signal.is_signed ? -std::ldexp(1.0, static_cast<int>(n) - 1) : 0.0;
  if (!(count >= min_count && count <= max_count) || std::abs(count) >= 9.2e18) return std::nullopt;
  const auto signed_count = static_cast<std::int64_t>(count);
  return static_cast<std::uint64_t>(signed_count) & LowMask(n);
}

}  // namespace wsdf::can
