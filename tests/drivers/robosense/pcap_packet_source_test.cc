#include "drivers/robosense/pcap_packet_source.h"

#include <gtest/gtest.h>

#include <pcap/pcap.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <vector>

#include "drivers/robosense/pcap_writer.h"
#include "robosense_test_util.h"

namespace wsdf {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("wsdf_robosense_" + name)).string();
}

TEST(PcapPacketSourceTest, ReadsTheRealCapture) {
  std::string error;
  PcapSourceOptions options;
  options.rate = 0.0;
  auto source = PcapPacketSource::Open(robosense::test_util::DataPath("helios16p.pcap"), options, &error);
  ASSERT_NE(source, nullptr) << error;
  std::size_t msop = 0, difop = 0;
  SensorTime first{}, last{};
  EXPECT_EQ(source->Run([&](SensorTime t, std::uint16_t port, std::span<const std::uint8_t> payload) {
    if (msop + difop == 0) first = t;
    last = t;
    EXPECT_EQ(payload.size(), 1248u);
    (port == 6699 ? msop : difop)++;
  }),
            "");
  EXPECT_EQ(msop, 750u);
  EXPECT_EQ(difop, 1u);
  EXPECT_EQ(source->stats().delivered, 751u);
  EXPECT_EQ(first, SensorTime(std::chrono::nanoseconds(1691031766681512000)));
  EXPECT_EQ(last, SensorTime(std::chrono::nanoseconds(1691031767180810000)));
}

TEST(PcapPacketSourceTest, PortFilterSelectsDifopOnly) {
  std::string error;
  PcapSourceOptions options;
  options.rate = 0.0;
  options.ports = {7788};
  auto source = PcapPacketSource::Open(robosense::test_util::DataPath("helios16p.pcap"), options, &error);
  ASSERT_NE(source, nullptr) << error;
  std::size_t count = 0;
  source->Run([&](SensorTime, std::uint16_t port, std::span<const std::uint8_t>) {
    EXPECT_EQ(port, 7788);
    ++count;
  });
  EXPECT_EQ(count, 1u);
}

TEST(PcapPacketSourceTest, PacesByCaptureTimestamps) {
  const std::string path = TempPath("paced.pcap");
  std::string error;
  {
    auto writer = PcapWriter::Open(path, PcapWriterOptions{}, &error);
    ASSERT_NE(writer, nullptr) << error;
    const std::vector<std::uint8_t> payload(16, 0);
    writer->Write(SensorTimeFromSeconds(10.0), 6699, payload);
    writer->Write(SensorTimeFromSeconds(10.2), 6699, payload);
  }
  PcapSourceOptions options;
  options.rate = 2.0;  // 0.2 s of capture takes at least 0.1 s.
  auto source = PcapPacketSource::Open(path, options, &error);
  ASSERT_NE(source, nullptr) << error;
  std::vector<std::chrono::steady_clock::time_point> arrivals;
  source->Run([&](SensorTime, std::uint16_t, std::span<const std::uint8_t>) {
    arrivals.push_back(std::chrono::steady_clock::now());
  });
  ASSERT_EQ(arrivals.size(), 2u);
  // A lower bound only (sleep_until never wakes early); no upper bound, so not a timing test.
  EXPECT_GE(arrivals[1] - arrivals[0], std::chrono::milliseconds(99));
  std::filesystem::remove(path);
}

TEST(PcapPacketSourceTest, StopEndsTheRun) {
  std::string error;
  PcapSourceOptions options;
  options.rate = 0.0;
  auto source = PcapPacketSource::Open(robosense::test_util::DataPath("helios16p.pcap"), options, &error);
  ASSERT_NE(source, nullptr) << error;
  std::size_t count = 0;
  source->Run([&](SensorTime, std::uint16_t, std::span<const std::uint8_t>) {
    if (++count == 10) source->Stop();
  });
  EXPECT_EQ(count, 10u);
}

TEST(PcapPacketSourceTest, MissingOrGarbageFileIsAnError) {
  std::string error;
  EXPECT_EQ(PcapPacketSource::Open("/nonexistent.pcap", PcapSourceOptions{}, &error), nullptr);
  EXPECT_NE(error, "");
  const std::string path = TempPath("garbage.pcap");
  std::ofstream(path) << "this is not a capture";
  error.clear();
  EXPECT_EQ(PcapPacketSource::Open(path, PcapSourceOptions{}, &error), nullptr);
  EXPECT_NE(error, "");
  std::filesystem::remove(path);
}

TEST(PcapPacketSourceTest, NonEthernetLinkTypeIsRejected) {
  const std::string path = TempPath("sll.pcap");
  pcap_t* dead = pcap_open_dead(DLT_LINUX_SLL, 65535);
  pcap_dumper_t* dumper = pcap_dump_open(dead, path.c_str());
  ASSERT_NE(dumper, nullptr);
  pcap_dump_close(dumper);
  pcap_close(dead);
  std::string error;
  EXPECT_EQ(PcapPacketSource::Open(path, PcapSourceOptions{}, &error), nullptr);
  EXPECT_NE(error.find("Ethernet"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(PcapPacketSourceTest, TruncatedFileReportsAnErrorAfterTheGoodRecords) {
  const std::string good = robosense::test_util::DataPath("helios16p.pcap");
  const std::string path = TempPath("truncated.pcap");
  std::filesystem::copy_file(good, path, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(path, 24 + 3 * (16 + 1290) + 100);  // Three records and a half.
  std::string error;
  PcapSourceOptions options;
  options.rate = 0.0;
  auto source = PcapPacketSource::Open(path, options, &error);
  ASSERT_NE(source, nullptr) << error;
  std::size_t count = 0;
  const std::string run_error =
      source->Run([&](SensorTime, std::uint16_t, std::span<const std::uint8_t>) { ++count; });
  EXPECT_EQ(count, 3u);
  EXPECT_NE(run_error, "");
  std::filesystem::remove(path);
}

TEST(PcapPacketSourceTest, UnparseableFramesAreCountedAndSkipped) {
  // A UDP frame to port 6699 that passes the BPF filter but is the first fragment of a larger
  // datagram (MF set), followed by a good one.
  std::vector<std::uint8_t> frame(14 + 20 + 8 + 4, 0);
  frame[12] = 0x08;
  frame[14] = 0x45;
  frame[16] = 0x00, frame[17] = 32;    // IP total length.
  frame[20] = 0x20;                    // More fragments.
  frame[23] = 17;                      // UDP.
  frame[36] = 0x1A, frame[37] = 0x2B;  // Destination port 6699.
  frame[39] = 12;                      // UDP length.
  const std::string path = TempPath("fragment.pcap");
  pcap_t* dead = pcap_open_dead(DLT_EN10MB, 65535);
  pcap_dumper_t* dumper = pcap_dump_open(dead, path.c_str());
  ASSERT_NE(dumper, nullptr);
  pcap_pkthdr header{};
  header.caplen = header.len = static_cast<bpf_u_int32>(frame.size());
  pcap_dump(reinterpret_cast<u_char*>(dumper), &header, frame.data());
  frame[20] = 0x00;  // Not a fragment any more.
  pcap_dump(reinterpret_cast<u_char*>(dumper), &header, frame.data());
  pcap_dump_close(dumper);
  pcap_close(dead);
  std::string error;
  PcapSourceOptions options;
  options.rate = 0.0;
  auto source = PcapPacketSource::Open(path, options, &error);
  ASSERT_NE(source, nullptr) << error;
  std::size_t count = 0;
  EXPECT_EQ(source->Run([&](SensorTime, std::uint16_t, std::span<const std::uint8_t> payload) {
    EXPECT_EQ(payload.size(), 4u);
    ++count;
  }),
            "");
  EXPECT_EQ(count, 1u);
  EXPECT_EQ(source->stats().records, 2u);
  EXPECT_EQ(source->stats().malformed, 1u);
  std::filesystem::remove(path);
}

TEST(PcapPacketSourceTest, FilterExpressionCoversVlan) {
  EXPECT_EQ(PcapFilterForPorts({6699}), "(udp dst port 6699) or (vlan and (udp dst port 6699))");
  PcapSourceOptions options;
  options.rate = -1.0;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf
