#include "drivers/robosense/pcap_writer.h"

#include <pcap/pcap.h>

#include <vector>

#include "drivers/robosense/byte_order.h"

namespace wsdf {
namespace {

using robosense::WriteU16Be;

constexpr std::size_t kEthernetBytes = 14;
constexpr std::size_t kVlanTagBytes = 4;
constexpr std::size_t kIpv4Bytes = 20;
constexpr std::size_t kUdpBytes = 8;
constexpr std::size_t kMaxUdpPayload = 65507;

std::uint16_t Ipv4Checksum(std::span<const std::uint8_t> header) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i + 1 < header.size(); i += 2) sum += robosense::ReadU16Be(header, i);
  while (sum > 0xFFFF) sum = (sum & 0xFFFF) + (sum >> 16);
  return static_cast<std::uint16_t>(~sum & 0xFFFF);
}

}  // namespace

std::string PcapWriterOptions::Validate() const {
  if (vlan_id && *vlan_id > 4095) return "vlan_id must be 0..4095";
  return {};
}

std::unique_ptr<PcapWriter> PcapWriter::Open(const std::string& path, const PcapWriterOptions& options,
                                             std::string* error) {
  if (std::string invalid = options.Validate(); !invalid.empty()) {
    *error = invalid;
    return nullptr;
  }
  pcap_t* handle = pcap_open_dead_with_tstamp_precision(DLT_EN10MB, 65535, PCAP_TSTAMP_PRECISION_MICRO);
  if (handle == nullptr) {
    *error = "pcap_open_dead failed";
    return nullptr;
  }
  pcap_dumper_t* dumper = pcap_dump_open(handle, path.c_str());
  if (dumper == nullptr) {
    *error = std::string("cannot create pcap file: ") + pcap_geterr(handle);
    pcap_close(handle);
    return nullptr;
  }
  return std::unique_ptr<PcapWriter>(new PcapWriter(handle, dumper, options));
}

PcapWriter::PcapWriter(pcap* handle, pcap_dumper* dumper, const PcapWriterOptions& options)
    : handle_(handle), dumper_(dumper), options_(options) {}

PcapWriter::~PcapWriter() {
  pcap_dump_close(dumper_);
  pcap_close(handle_);
}

bool PcapWriter::Write(SensorTime stamp, std::uint16_t destination_port,
                       std::span<const std::uint8_t> payload) {
  const auto micros = std::chrono::floor<std::chrono::microseconds>(stamp.time_since_epoch()).count();
  if (payload.size() > kMaxUdpPayload || micros < 0) return false;
  const std::size_t link_bytes = kEthernetBytes + (options_.vlan_id ? kVlanTagBytes : 0);
  std::vector<std::uint8_t> frame(link_bytes + kIpv4Bytes + kUdpBytes + payload.size(), 0);
  std::span<std::uint8_t> bytes(frame);
  // Ethernet II: locally administered MACs, then the optional 802.1Q tag and the IPv4 EtherType.
  const std::array<std::uint8_t, 12> macs = {0x02, 0, 0, 0, 0, 0x02, 0x02, 0, 0, 0, 0, 0x01};
  std::copy(macs.begin(), macs.end(), frame.begin());
  std::size_t offset = 12;
  if (options_.vlan_id) {
    WriteU16Be(bytes, offset, 0x8100);
    WriteU16Be(bytes, offset + 2, *options_.vlan_id);
    offset += kVlanTagBytes;
  }
  WriteU16Be(bytes, offset, 0x0800);
  const std::size_t ip = link_bytes;
  frame[ip] = 0x45;  // Version 4, 20-byte header.
  WriteU16Be(bytes, ip + 2, static_cast<std::uint16_t>(kIpv4Bytes + kUdpBytes + payload.size()));
  WriteU16Be(bytes, ip + 4, ip_identification_++);
  WriteU16Be(bytes, ip + 6, 0x4000);  // Don't fragment.
  frame[ip + 8] = 64;                 // TTL.
  frame[ip + 9] = 17;                 // UDP.
  std::copy(options_.source_ip.begin(), options_.source_ip.end(), frame.begin() + static_cast<long>(ip + 12));
  std::copy(options_.destination_ip.begin(), options_.destination_ip.end(),
            frame.begin() + static_cast<long>(ip + 16));
  WriteU16Be(bytes, ip + 10, Ipv4Checksum(bytes.subspan(ip, kIpv4Bytes)));
  const std::size_t udp = ip + kIpv4Bytes;
  WriteU16Be(bytes, udp, options_.source_port);
  WriteU16Be(bytes, udp + 2, destination_port);
  WriteU16Be(bytes, udp + 4, static_cast<std::uint16_t>(kUdpBytes + payload.size()));
  std::copy(payload.begin(), payload.end(), frame.begin() + static_cast<long>(udp + kUdpBytes));

  pcap_pkthdr header{};
  header.ts.tv_sec = static_cast<time_t>(micros / 1000000);
  header.ts.tv_usec = static_cast<suseconds_t>(micros % 1000000);
  header.caplen = static_cast<bpf_u_int32>(frame.size());
  header.len = header.caplen;
  pcap_dump(reinterpret_cast<u_char*>(dumper_), &header, frame.data());
  ++packets_written_;
  return true;
}

bool PcapWriter::Flush() { return pcap_dump_flush(dumper_) == 0; }

}  // namespace wsdf
