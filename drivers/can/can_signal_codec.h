#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "drivers/can/can_signal.h"

namespace wsdf::can {

/// Signal extraction and insertion with DBC semantics (cantools / Vector DBC). Bits are numbered
/// byte * 8 + bit, bit 0 being the LSB of a byte. Little-endian (Intel) signals start at their LSB and
/// run upward; big-endian (Motorola) signals start at their MSB and run toward bit 0 of the byte, then on
/// at bit 7 of the next byte (the DBC "sawtooth"). Pure functions; thread-safe.

/// True when every bit of the signal lies inside a payload of `payload_length` bytes.
bool SignalFits(unsigned start_bit, unsigned length_bits, ByteOrder order, std::size_t payload_length);

/// The raw unsigned bits of `signal`, right-aligned. Precondition: the signal fits `payload` (asserted).
std::uint64_t ExtractRaw(std::span<const std::uint8_t> payload, const CanSignal& signal);

/// Writes the low `length_bits` bits of `raw` into the signal's bits, leaving other bits unchanged.
/// Precondition: the signal fits `payload` (asserted).
void InsertRaw(std::span<std::uint8_t> payload, const CanSignal& signal, std::uint64_t raw);

/// Physical value (in the signal's unit) of raw bits: sign-extended if signed, then raw * factor + offset.
double RawToPhysical(const CanSignal& signal, std::uint64_t raw);

/// Raw bits for a physical value (rounded to the nearest count); nullopt when the value is not finite or
/// its count does not fit the signal's width and signedness.
std::optional<std::uint64_t> PhysicalToRaw(const CanSignal& signal, double physical);

/// As PhysicalToRaw, but a finite value beyond the signal's range gets the nearest representable count
/// (what a sensor does at the end of its measuring range) and sets `*saturated` (which is left unchanged
/// otherwise); nullopt only for a non-finite value.
std::optional<std::uint64_t> PhysicalToRawSaturating(const CanSignal& signal, double physical,
                                                     bool* saturated);

}  // namespace wsdf::can
