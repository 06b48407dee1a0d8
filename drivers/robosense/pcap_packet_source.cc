#include "drivers/robosense/pcap_packet_source.h"

#include <pcap/pcap.h>

#include <cmath>
#include <span>
#include <thread>

#include "drivers/robosense/udp_frame_parser.h"

namespace wsdf {
namespace {

bool InstallFilter(pcap_t* handle, const std::string& expression, std::string* error) {
  bpf_program program{};
  if (pcap_compile(handle, &program, expression.c_str(), 1, PCAP_NETMASK_UNKNOWN) != 0) {
    *error = std::string("pcap_compile: ") + pcap_geterr(handle);
    return false;
  }
  const bool ok = pcap_setfilter(handle, &program) == 0;
  if (!ok) *error = std::string("pcap_setfilter: ") + pcap_geterr(handle);
  pcap_freecode(&program);
  return ok;
}

}  // namespace

std::string PcapSourceOptions::Validate() const {
  if (!(rate >= 0.0) || !std::isfinite(rate)) return "rate must be >= 0 (0 = as fast as possible)";
  for (std::uint16_t port : ports) {
    if (port == 0) return "ports must be non-zero";
  }
  return {};
}

std::string PcapFilterForPorts(const std::vector<std::uint16_t>& ports) {
  if (ports.empty()) return "udp or (vlan and udp)";
  std::string any_port;
  for (std::uint16_t port : ports) {
    if (!any_port.empty()) any_port += " or ";
    any_port += "udp dst port " + std::to_string(port);
  }
  return "(" + any_port + ") or (vlan and (" + any_port + "))";
}

std::unique_ptr<PcapPacketSource> PcapPacketSource::Open(const std::string& path,
                                                         const PcapSourceOptions& options,
                                                         std::string* error) {
  if (std::string invalid = options.Validate(); !invalid.empty()) {
    *error = invalid;
    return nullptr;
  }
  std::array<char, PCAP_ERRBUF_SIZE> errbuf{};
  pcap_t* handle =
      pcap_open_offline_with_tstamp_precision(path.c_str(), PCAP_TSTAMP_PRECISION_NANO, errbuf.data());
  if (handle == nullptr) {
    *error = "cannot open capture " + path + ": " + errbuf.data();
    return nullptr;
  }
  if (pcap_datalink(handle) != DLT_EN10MB) {
    *error = path + ": only Ethernet captures are supported (link type " +
             std::to_string(pcap_datalink(handle)) + ")";
    pcap_close(handle);
    return nullptr;
  }
  if (!InstallFilter(handle, PcapFilterForPorts(options.ports), error)) {
    pcap_close(handle);
    return nullptr;
  }
  return std::unique_ptr<PcapPacketSource>(new PcapPacketSource(handle, options));
}

PcapPacketSource::PcapPacketSource(pcap* handle, const PcapSourceOptions& options)
    : handle_(handle), options_(options) {}

PcapPacketSource::~PcapPacketSource() { pcap_close(handle_); }

std::string PcapPacketSource::Run(const PacketCallback& on_packet) {
  pcap_pkthdr* header = nullptr;
  const u_char* data = nullptr;
  while (!stop_requested_) {
    const int status = pcap_next_ex(handle_, &header, &data);
    if (status == PCAP_ERROR_BREAK) return {};  // End of file.
    if (status != 1) return std::string("reading capture failed: ") + pcap_geterr(handle_);
    ++stats_.records;
    if (header->caplen < header->len) ++stats_.truncated_captures;
    UdpDatagram datagram;
    if (ParseEthernetUdp(std::span<const std::uint8_t>(data, header->caplen), &datagram) !=
        UdpFrameError::kNone) {
      ++stats_.malformed;
      continue;
    }
    const SensorTime capture_time(std::chrono::seconds(header->ts.tv_sec) +
                                  std::chrono::nanoseconds(header->ts.tv_usec));  // ns precision.
    Pace(capture_time);
    ++stats_.delivered;
    on_packet(capture_time, datagram.destination_port, datagram.payload);
  }
  return {};
}

void PcapPacketSource::Pace(SensorTime capture_time) {
  if (options_.rate <= 0.0) return;
  const auto now = std::chrono::steady_clock::now();
  if (!pacing_started_) {
    pacing_started_ = true;
    first_capture_time_ = capture_time;
    first_wall_time_ = now;
    return;
  }
  const double capture_elapsed_s = ToSeconds(capture_time - first_capture_time_);
  if (capture_elapsed_s <= 0.0) return;  // Out-of-order records are delivered at once.
  const auto due = first_wall_time_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                          std::chrono::duration<double>(capture_elapsed_s / options_.rate));
  if (due > now) std::this_thread::sleep_until(due);
}

}  // namespace wsdf
