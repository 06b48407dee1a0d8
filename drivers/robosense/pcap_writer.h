#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "core/common/sensor_time.h"

struct pcap;
struct pcap_dumper;

namespace wsdf {

/// Addresses written into the synthesised Ethernet/IPv4/UDP headers.
struct PcapWriterOptions {
  /// IPv4 source address (default: the LiDAR's factory address).
  std::array<std::uint8_t, 4> source_ip{192, 168, 1, 200};
  /// IPv4 destination address (default: the host's factory address).
  std::array<std::uint8_t, 4> destination_ip{192, 168, 1, 102};
  /// UDP source port written into every datagram.
  std::uint16_t source_port = 6699;
  /// If set, frames carry an 802.1Q tag with this VLAN id (0..4095).
  std::optional<std::uint16_t> vlan_id;

  std::string Validate() const;
};

/// Writes UDP datagrams into a classic pcap file (Ethernet link type, microsecond timestamps) through
/// libpcap (pcap_open_dead + pcap_dump_open). Headers are synthesised: Ethernet II (+ optional
/// 802.1Q), IPv4 without options (checksum filled in), UDP (checksum 0 = none).
/// Not thread-safe. Closes the file in the destructor.
class PcapWriter {
 public:
  /// Creates `path`. Returns nullptr and sets `*error` on failure.
  static std::unique_ptr<PcapWriter> Open(const std::string& path, const PcapWriterOptions& options,
                                          std::string* error);
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  /// Appends one datagram stamped `stamp` to `destination_port`. False if the payload is too large
  /// for one unfragmented IPv4 datagram (65507 bytes) or the stamp is before 1970.
  bool Write(SensorTime stamp, std::uint16_t destination_port, std::span<const std::uint8_t> payload);
  /// Flushes buffered records to the file. False on an I/O error.
  bool Flush();

  std::uint64_t packets_written() const { return packets_written_; }

 private:
  PcapWriter(pcap* handle, pcap_dumper* dumper, const PcapWriterOptions& options);

  pcap* handle_;
  pcap_dumper* dumper_;
  PcapWriterOptions options_;
  std::uint16_t ip_identification_ = 0;
  std::uint64_t packets_written_ = 0;
};

}  // namespace wsdf
