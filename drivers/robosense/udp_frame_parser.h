#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace wsdf {

/// Why a captured link-layer frame did not yield a UDP payload.
enum class UdpFrameError { kNone, kTruncated, kNotIpv4, kNotUdp, kFragmented, kBadLength };

std::string_view UdpFrameErrorName(UdpFrameError error);

/// A UDP datagram found inside a captured frame; `payload` points into the frame's bytes.
struct UdpDatagram {
  std::uint16_t source_port = 0;
  std::uint16_t destination_port = 0;
  std::span<const std::uint8_t> payload;
};

/// Extracts the UDP payload from an Ethernet II frame: up to two VLAN tags (802.1Q 0x8100, 802.1ad
/// 0x88A8), IPv4 with options (IHL), no fragments; the payload length is the UDP length field, so
/// Ethernet padding and trailers are trimmed. Pure; thread-safe.
UdpFrameError ParseEthernetUdp(std::span<const std::uint8_t> frame, UdpDatagram* datagram);

}  // namespace wsdf
