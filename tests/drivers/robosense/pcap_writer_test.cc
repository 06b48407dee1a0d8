#include "drivers/robosense/pcap_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "robosense_test_util.h"

namespace wsdf {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("wsdf_robosense_" + name)).string();
}

TEST(PcapWriterTest, WrittenCaptureReadsBackWithStampsPortsAndPayloads) {
  const std::string path = TempPath("writer.pcap");
  std::string error;
  {
    auto writer = PcapWriter::Open(path, PcapWriterOptions{}, &error);
    ASSERT_NE(writer, nullptr) << error;
    const std::vector<std::uint8_t> msop(1248, 0x11), difop(1248, 0x22);
    EXPECT_TRUE(writer->Write(SensorTimeFromSeconds(1000.000001), 6699, msop));
    EXPECT_TRUE(writer->Write(SensorTimeFromSeconds(1000.5), 7788, difop));
    EXPECT_EQ(writer->packets_written(), 2u);
  }
  const auto packets = robosense::test_util::ReadCapture(path);
  ASSERT_EQ(packets.size(), 2u);
  EXPECT_EQ(packets[0].time, SensorTimeFromSeconds(1000.000001));
  EXPECT_EQ(packets[0].port, 6699);
  EXPECT_EQ(packets[0].payload, std::vector<std::uint8_t>(1248, 0x11));
  EXPECT_EQ(packets[1].port, 7788);
  std::filesystem::remove(path);
}

TEST(PcapWriterTest, VlanTaggedCaptureIsFilteredAndParsed) {
  const std::string path = TempPath("writer_vlan.pcap");
  std::string error;
  PcapWriterOptions options;
  options.vlan_id = 42;
  {
    auto writer = PcapWriter::Open(path, options, &error);
    ASSERT_NE(writer, nullptr) << error;
    EXPECT_TRUE(writer->Write(SensorTimeFromSeconds(5.0), 6699, std::vector<std::uint8_t>(1248, 0x33)));
  }
  const auto packets = robosense::test_util::ReadCapture(path);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].payload.size(), 1248u);
  std::filesystem::remove(path);
}

TEST(PcapWriterTest, RejectsOversizedPayloadAndNegativeTime) {
  const std::string path = TempPath("writer_reject.pcap");
  std::string error;
  auto writer = PcapWriter::Open(path, PcapWriterOptions{}, &error);
  ASSERT_NE(writer, nullptr) << error;
  EXPECT_FALSE(writer->Write(SensorTimeFromSeconds(1.0), 6699, std::vector<std::uint8_t>(70000, 0)));
  EXPECT_FALSE(writer->Write(SensorTimeFromSeconds(-1.0), 6699, std::vector<std::uint8_t>(10, 0)));
  EXPECT_EQ(writer->packets_written(), 0u);
  writer.reset();
  std::filesystem::remove(path);
}

TEST(PcapWriterTest, UnwritablePathAndBadVlanAreErrors) {
  std::string error;
  EXPECT_EQ(PcapWriter::Open("/nonexistent-dir/x.pcap", PcapWriterOptions{}, &error), nullptr);
  EXPECT_NE(error, "");
  PcapWriterOptions options;
  options.vlan_id = 5000;
  EXPECT_EQ(PcapWriter::Open(TempPath("never.pcap"), options, &error), nullptr);
}

}  // namespace
}  // namespace wsdf
