#include "drivers/robosense/udp_frame_parser.h"

#include "drivers/robosense/byte_order.h"

namespace wsdf {
namespace {

using robosense::ReadU16Be;

constexpr std::size_t kMacBytes = 12;
constexpr std::uint16_t kEtherTypeIpv4 = 0x0800;
constexpr std::uint16_t kEtherTypeVlan = 0x8100;
constexpr std::uint16_t kEtherTypeQinQ = 0x88A8;
constexpr int kMaxVlanTags = 2;
constexpr std::uint8_t kProtocolUdp = 17;
constexpr std::size_t kUdpHeaderBytes = 8;

}  // namespace

std::string_view UdpFrameErrorName(UdpFrameError error) {
  switch (error) {
    case UdpFrameError::kNone:
      return "ok";
    case UdpFrameError::kTruncated:
      return "truncated frame";
    case UdpFrameError::kNotIpv4:
      return "not IPv4";
    case UdpFrameError::kNotUdp:
      return "not UDP";
    case UdpFrameError::kFragmented:
      return "IP fragment";
    case UdpFrameError::kBadLength:
      return "inconsistent length field";
  }
  return "unknown";
}

UdpFrameError ParseEthernetUdp(std::span<const std::uint8_t> frame, UdpDatagram* datagram) {
  std::size_t offset = kMacBytes;
  if (frame.size() < offset + 2) return UdpFrameError::kTruncated;
  std::uint16_t ether_type = ReadU16Be(frame, offset);
  for (int tags = 0; (ether_type == kEtherTypeVlan || ether_type == kEtherTypeQinQ) && tags < kMaxVlanTags;
       ++tags) {
    offset += 4;
    if (frame.size() < offset + 2) return UdpFrameError::kTruncated;
    ether_type = ReadU16Be(frame, offset);
  }
  if (ether_type != kEtherTypeIpv4) return UdpFrameError::kNotIpv4;
  const std::size_t ip = offset + 2;
  if (frame.size() < ip + 20) return UdpFrameError::kTruncated;
  if ((frame[ip] >> 4) != 4) return UdpFrameError::kNotIpv4;
  const std::size_t ip_header_bytes = static_cast<std::size_t>(frame[ip] & 0x0F) * 4;
  const std::size_t ip_total_bytes = ReadU16Be(frame, ip + 2);
  if (ip_header_bytes < 20 || ip_total_bytes < ip_header_bytes + kUdpHeaderBytes) {
    return UdpFrameError::kBadLength;
  }
  if ((ReadU16Be(frame, ip + 6) & 0x3FFF) != 0) return UdpFrameError::kFragmented;  // MF or offset.
  if (frame[ip + 9] != kProtocolUdp) return UdpFrameError::kNotUdp;
  if (frame.size() < ip + ip_total_bytes) return UdpFrameError::kTruncated;
  const std::size_t udp = ip + ip_header_bytes;
  const std::size_t udp_bytes = ReadU16Be(frame, udp + 4);
  if (udp_bytes < kUdpHeaderBytes || udp + udp_bytes > ip + ip_total_bytes) return UdpFrameError::kBadLength;
  datagram->source_port = ReadU16Be(frame, udp);
  datagram->destination_port = ReadU16Be(frame, udp + 2);
  datagram->payload = frame.subspan(udp + kUdpHeaderBytes, udp_bytes - kUdpHeaderBytes);
  return UdpFrameError::kNone;
}

}  // namespace wsdf
