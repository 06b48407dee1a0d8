#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace wsdf::robosense {

/// Big-endian (network order) field access for the RoboSense packets. Callers check bounds first.
inline std::uint16_t ReadU16Be(std::span<const std::uint8_t> bytes, std::size_t offset) {
  return static_cast<std::uint16_t>((bytes[offset] << 8) | bytes[offset + 1]);
}

inline std::uint32_t ReadU24Be(std::span<const std::uint8_t> bytes, std::size_t offset) {
  return (static_cast<std::uint32_t>(bytes[offset]) << 16) |
         (static_cast<std::uint32_t>(bytes[offset + 1]) << 8) | bytes[offset + 2];
}

inline std::uint64_t ReadUnsignedBe(std::span<const std::uint8_t> bytes, std::size_t offset,
                                    std::size_t length) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < length; ++i) value = (value << 8) | bytes[offset + i];
  return value;
}

inline void WriteU16Be(std::span<std::uint8_t> bytes, std::size_t offset, std::uint16_t value) {
  bytes[offset] = static_cast<std::uint8_t>(value >> 8);
  bytes[offset + 1] = static_cast<std::uint8_t>(value & 0xFF);
}

inline void WriteUnsignedBe(std::span<std::uint8_t> bytes, std::size_t offset, std::size_t length,
                            std::uint64_t value) {
  for (std::size_t i = 0; i < length; ++i) {
    bytes[offset + length - 1 - i] = static_cast<std::uint8_t>(value & 0xFF);
    value >>= 8;
  }
}

}  // namespace wsdf::robosense
