#include "drivers/robosense/udp_frame_parser.h"

#include <gtest/gtest.h>

#include <vector>

namespace wsdf {
namespace {

// Ethernet + [802.1Q] + IPv4 (20 B) + UDP to port 6699 carrying `payload_bytes` bytes of 0xAB.
std::vector<std::uint8_t> Frame(std::size_t payload_bytes, bool vlan = false, std::size_t padding = 0) {
  std::vector<std::uint8_t> f;
  f.reserve(64 + payload_bytes +
            padding);  // no reallocation: GCC 12 -O3 reports a false -Warray-bounds in it
  f.assign(12, 0x02);
  if (vlan) f.insert(f.end(), {0x81, 0x00, 0x00, 0x05});
  f.insert(f.end(), {0x08, 0x00});
  const std::size_t ip_total = 20 + 8 + payload_bytes;
  f.insert(f.end(), {0x45,
                     0x00,
                     static_cast<std::uint8_t>(ip_total >> 8),
                     static_cast<std::uint8_t>(ip_total & 0xFF),
                     0x00,
                     0x01,
                     0x40,
                     0x00,
                     64,
                     17,
                     0,
                     0,
                     192,
                     168,
                     1,
                     200,
                     192,
                     168,
                     1,
                     102});
  const std::size_t udp_total = 8 + payload_bytes;
  f.insert(f.end(), {0x1A, 0x2B, 0x1A, 0x2B, static_cast<std::uint8_t>(udp_total >> 8),
                     static_cast<std::uint8_t>(udp_total & 0xFF), 0, 0});
  f.insert(f.end(), payload_bytes, 0xAB);
  f.insert(f.end(), padding, 0x00);
  return f;
}

constexpr std::size_t kIpOffset = 14;

TEST(UdpFrameParserTest, ExtractsPayloadAndPorts) {
  const auto frame = Frame(1248);
  UdpDatagram datagram;
  ASSERT_EQ(ParseEthernetUdp(frame, &datagram), UdpFrameError::kNone);
  EXPECT_EQ(datagram.destination_port, 6699);
  EXPECT_EQ(datagram.source_port, 6699);
  EXPECT_EQ(datagram.payload.size(), 1248u);
  EXPECT_EQ(datagram.payload[0], 0xAB);
}

TEST(UdpFrameParserTest, HandlesVlanTagAndTrimsPadding) {
  const auto frame = Frame(4, /*vlan=*/true, /*padding=*/20);
  UdpDatagram datagram;
  ASSERT_EQ(ParseEthernetUdp(frame, &datagram), UdpFrameError::kNone);
  EXPECT_EQ(datagram.payload.size(), 4u);
}

TEST(UdpFrameParserTest, RejectsTruncatedFrames) {
  auto frame = Frame(1248);
  UdpDatagram datagram;
  EXPECT_EQ(ParseEthernetUdp(std::span(frame).first(10), &datagram), UdpFrameError::kTruncated);
  EXPECT_EQ(ParseEthernetUdp(std::span(frame).first(30), &datagram), UdpFrameError::kTruncated);
  EXPECT_EQ(ParseEthernetUdp(std::span(frame).first(frame.size() - 1), &datagram), UdpFrameError::kTruncated);
}

TEST(UdpFrameParserTest, RejectsNonIpv4NonUdpAndFragments) {
  UdpDatagram datagram;
  auto arp = Frame(8);
  arp[12] = 0x08, arp[13] = 0x06;
  EXPECT_EQ(ParseEthernetUdp(arp, &datagram), UdpFrameError::kNotIpv4);
  auto tcp = Frame(8);
  tcp[kIpOffset + 9] = 6;
  EXPECT_EQ(ParseEthernetUdp(tcp, &datagram), UdpFrameError::kNotUdp);
  auto fragment = Frame(8);
  fragment[kIpOffset + 6] = 0x20;  // More fragments.
  EXPECT_EQ(ParseEthernetUdp(fragment, &datagram), UdpFrameError::kFragmented);
}

TEST(UdpFrameParserTest, RejectsInconsistentLengths) {
  UdpDatagram datagram;
  auto bad_udp = Frame(8);
  bad_udp[kIpOffset + 20 + 5] = 0xFF;  // UDP length beyond the IP datagram.
  EXPECT_EQ(ParseEthernetUdp(bad_udp, &datagram), UdpFrameError::kBadLength);
  auto bad_ihl = Frame(8);
  bad_ihl[kIpOffset] = 0x43;  // IHL 3 < 5.
  EXPECT_EQ(ParseEthernetUdp(bad_ihl, &datagram), UdpFrameError::kBadLength);
}

}  // namespace
}  // namespace wsdf
