#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

namespace wsdf {

/// A 256-bit ORB binary descriptor (32 bytes, OpenCV's layout).
using OrbDescriptor = std::array<std::uint8_t, 32>;

/// Number of differing bits between two descriptors, 0 .. 256.
inline int HammingDistance(const OrbDescriptor& a, const OrbDescriptor& b) {
  int bits = 0;
  for (std::size_t i = 0; i < a.size(); i += 8) {
    std::uint64_t wa = 0, wb = 0;
    std::memcpy(&wa, a.data() + i, 8);
    std::memcpy(&wb, b.data() + i, 8);
    bits += std::popcount(wa ^ wb);
  }
  return bits;
}

}  // namespace wsdf
