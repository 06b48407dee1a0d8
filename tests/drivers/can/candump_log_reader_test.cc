#include "drivers/can/candump_log_reader.h"

#include <sstream>

#include <gtest/gtest.h>

namespace wsdf::can {
namespace {

const std::string kDataDir = std::string(WSDF_TEST_DATA_DIR) + "/can/";

TEST(CandumpLogReaderTest, ReadsEveryFrameOfTheExampleLog) {
  std::string error;
  const std::unique_ptr<CandumpLogReader> reader = CandumpLogReader::Open(kDataDir + "example.log", &error);
  ASSERT_NE(reader, nullptr) << error;
  std::vector<CandumpRecord> records;
  while (std::optional<CandumpRecord> record = reader->Next()) records.push_back(*record);
  ASSERT_EQ(records.size(), 5u);
  EXPECT_EQ(records[0].frame.id, 0x0CF02AE2u);
  EXPECT_EQ(records[2].frame.id, 0x181u);
  EXPECT_EQ(records[4].frame.stamp.time_since_epoch().count(), 1'700'000'000'020'000'000);
  EXPECT_EQ(reader->stats().errors, 0u);
  EXPECT_EQ(reader->last_error(), "");
}

TEST(CandumpLogReaderTest, SkipsCommentsAndReportsBadLinesWithLineNumbers) {
  std::string error;
  const std::unique_ptr<CandumpLogReader> reader = CandumpLogReader::Open(kDataDir + "malformed.log", &error);
  ASSERT_NE(reader, nullptr) << error;
  std::vector<std::uint32_t> ids;
  while (std::optional<CandumpRecord> record = reader->Next()) ids.push_back(record->frame.id);
  EXPECT_EQ(ids, (std::vector<std::uint32_t>{0x123, 0x7FF}));
  EXPECT_EQ(reader->stats().lines, 7u);
  EXPECT_EQ(reader->stats().skipped, 2u);
  EXPECT_EQ(reader->stats().errors, 3u);
  EXPECT_EQ(reader->first_error(), kDataDir + "malformed.log:4: odd number of hex digits in CAN data");
  EXPECT_EQ(reader->last_error(), kDataDir + "malformed.log:6: line does not start with '(' timestamp");
}

TEST(CandumpLogReaderTest, ReadsFromAStreamWithWindowsLineEnds) {
  std::istringstream input("(1.000000) can0 001#01\r\n(2.000000) can0 002#02\r\n");
  CandumpLogReader reader(input, "stream");
  EXPECT_EQ(reader.Next()->frame.id, 1u);
  EXPECT_EQ(reader.Next()->frame.id, 2u);
  EXPECT_FALSE(reader.Next().has_value());
}

TEST(CandumpLogReaderTest, RejectsOverlongLines) {
  std::istringstream input("(1.000000) can0 001#" + std::string(9000, '0') + "\n");
  CandumpLogReader reader(input, "long");
  EXPECT_FALSE(reader.Next().has_value());
  EXPECT_EQ(reader.stats().errors, 1u);
  EXPECT_NE(reader.last_error().find("long:1: line longer"), std::string::npos);
}

TEST(CandumpLogReaderTest, MissingFileIsAnError) {
  std::string error;
  EXPECT_EQ(CandumpLogReader::Open(kDataDir + "does-not-exist.log", &error), nullptr);
  EXPECT_NE(error.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace wsdf::can
