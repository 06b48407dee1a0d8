#include "drivers/can/candump_log_writer.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "drivers/can/candump_log_reader.h"

namespace wsdf::can {
namespace {

CandumpRecord Record(std::int64_t ns, std::uint32_t id, bool extended,
                     std::initializer_list<std::uint8_t> data) {
  CandumpRecord record;
  record.interface = "can0";
  record.frame.stamp = SensorTime(SensorDuration(ns));
  record.frame.id = id;
  record.frame.extended = extended;
  record.frame.length = static_cast<std::uint8_t>(data.size());
  std::copy(data.begin(), data.end(), record.frame.data.begin());
  return record;
}

TEST(CandumpLogWriterTest, WritesCandumpLogLines) {
  std::ostringstream output;
  CandumpLogWriter writer(output);
  EXPECT_TRUE(writer.Write(Record(1'700'000'000'123'456'000, 0x123, false, {0xDE, 0xAD, 0xBE, 0xEF})));
  EXPECT_TRUE(writer.Write(Record(1'700'000'000'200'000'000, 0x0CF02AE2, true, {0x00, 0x7D})));
  EXPECT_EQ(output.str(),
            "(1700000000.123456) can0 123#DEADBEEF\n"
            "(1700000000.200000) can0 0CF02AE2#007D\n");
  EXPECT_EQ(writer.stats().written, 2u);
}

TEST(CandumpLogWriterTest, RejectsUnloggableRecordsAndCountsThem) {
  std::ostringstream output;
  CandumpLogWriter writer(output);
  EXPECT_FALSE(writer.Write(Record(-5, 0x1, false, {})));
  EXPECT_EQ(writer.stats().rejected, 1u);
  EXPECT_EQ(output.str(), "");
}

TEST(CandumpLogWriterTest, FailedStreamIsRejected) {
  std::ostringstream output;
  output.setstate(std::ios::badbit);
  CandumpLogWriter writer(output);
  EXPECT_FALSE(writer.Write(Record(1'000, 0x1, false, {})));
  EXPECT_EQ(writer.stats().rejected, 1u);
}

TEST(CandumpLogWriterTest, ReaderReadsBackWhatTheWriterWrote) {
  std::stringstream log;
  CandumpLogWriter writer(log);
  const CandumpRecord original = Record(42'000'001'000, 0x1FFFFFFF, true, {1, 2, 3, 4, 5, 6, 7, 8});
  writer.Write(original);
  CandumpLogReader reader(log, "roundtrip");
  const std::optional<CandumpRecord> read = reader.Next();
  ASSERT_TRUE(read.has_value()) << reader.last_error();
  EXPECT_EQ(read->frame.id, original.frame.id);
  EXPECT_EQ(read->frame.stamp, original.frame.stamp);
  EXPECT_EQ(read->frame.data, original.frame.data);
}

// can-utils' own parser (log2asc uses the same parse_canframe as canplayer) must accept our output.
TEST(CandumpLogWriterTest, CanUtilsLog2AscAcceptsTheOutput) {
  if (std::system("command -v log2asc >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "can-utils log2asc not installed";
  const std::string log_path = std::string(WSDF_BINARY_DIR) + "/candump_writer_test.log";
  const std::string asc_path = std::string(WSDF_BINARY_DIR) + "/candump_writer_test.asc";
  {
    std::ofstream file(log_path);
    CandumpLogWriter writer(file);
    writer.Write(Record(1'700'000'000'000'000'000, 0x123, false, {0xDE, 0xAD}));
    writer.Write(Record(1'700'000'000'100'000'000, 0x0CF02AE2, true, {0x00, 0x7D, 0x00, 0x7D}));
  }
  ASSERT_EQ(std::system(("log2asc -I " + log_path + " -O " + asc_path + " can0").c_str()), 0);
  std::ifstream asc(asc_path);
  std::string text;
  for (std::string line; std::getline(asc, line);) text += line + "\n";
  EXPECT_NE(text.find("123             Rx   d 2 DE AD"), std::string::npos) << text;
  EXPECT_NE(text.find("CF02AE2x        Rx   d 4 00 7D 00 7D"), std::string::npos) << text;
  std::remove(log_path.c_str());
  std::remove(asc_path.c_str());
}

}  // namespace
}  // namespace wsdf::can
