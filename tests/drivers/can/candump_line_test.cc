#include "drivers/can/candump_line.h"

#include <gtest/gtest.h>

namespace wsdf::can {
namespace {

CandumpRecord Parse(const std::string& line) {
  std::string error;
  const std::optional<CandumpRecord> record = ParseCandumpLine(line, &error);
  EXPECT_TRUE(record.has_value()) << line << ": " << error;
  return record.value_or(CandumpRecord{});
}

std::string ErrorOf(const std::string& line) {
  std::string error;
  EXPECT_FALSE(ParseCandumpLine(line, &error).has_value()) << line;
  return error;
}

TEST(CandumpLineTest, ParsesStandardFrame) {
  const CandumpRecord record = Parse("(1700000000.123456) can0 123#DEADBEEF");
  EXPECT_EQ(record.interface, "can0");
  EXPECT_EQ(record.frame.stamp.time_since_epoch().count(), 1'700'000'000'123'456'000);
  EXPECT_EQ(record.frame.id, 0x123u);
  EXPECT_FALSE(record.frame.extended);
  ASSERT_EQ(record.frame.length, 4);
  EXPECT_EQ(record.frame.data[0], 0xDE);
  EXPECT_EQ(record.frame.data[3], 0xEF);
}

TEST(CandumpLineTest, ParsesExtendedJ1939Frame) {
  const CandumpRecord record = Parse("(1700000000.123456) can0 18F02AE2#007D007D007DFF00");
  EXPECT_TRUE(record.frame.extended);
  EXPECT_FALSE(record.frame.error);
  EXPECT_EQ(record.frame.id, 0x18F02AE2u);
  EXPECT_EQ(record.frame.length, 8);
  EXPECT_EQ(record.frame.data[6], 0xFF);
}

TEST(CandumpLineTest, EightDigitIdWithErrorFlagIsAnErrorFrame) {
  const CandumpRecord record = Parse("(0000000001.000000) can0 20000040#0000000000000000");
  EXPECT_TRUE(record.frame.error);
  EXPECT_FALSE(record.frame.extended);
  EXPECT_EQ(record.frame.id, 0x40u);  // CAN_ERR_BUSOFF.
}

TEST(CandumpLineTest, ParsesRemoteFrames) {
  const CandumpRecord plain = Parse("(1.000000) vcan0 123#R");
  EXPECT_TRUE(plain.frame.remote);
  EXPECT_EQ(plain.frame.length, 0);
  const CandumpRecord with_length = Parse("(1.000000) vcan0 123#R4");
  EXPECT_EQ(with_length.frame.length, 4);
}

TEST(CandumpLineTest, ParsesCanFdFrame) {
  const CandumpRecord record = Parse("(1.000000) can1 123##1112233");
  EXPECT_TRUE(record.frame.fd);
  EXPECT_EQ(record.frame.fd_flags, CanFrame::kFdBitRateSwitch);
  ASSERT_EQ(record.frame.length, 3);
  EXPECT_EQ(record.frame.data[2], 0x33);
  const std::string twelve = "(1.000000) can1 12345678##0" + std::string(24, 'A');
  EXPECT_EQ(Parse(twelve).frame.length, 12);
}

TEST(CandumpLineTest, AcceptsDotsLowercaseNanosecondsAndDirectionSuffix) {
  const CandumpRecord record = Parse("(1700000000.123456789) can0 1ab#de.ad.be.ef T");
  EXPECT_EQ(record.frame.stamp.time_since_epoch().count(), 1'700'000'000'123'456'789);
  EXPECT_EQ(record.frame.id, 0x1ABu);
  EXPECT_EQ(record.frame.length, 4);
}

TEST(CandumpLineTest, ParsesLen8Dlc) {
  const CandumpRecord record = Parse("(1.000000) can0 123#1122334455667788_E");
  EXPECT_EQ(record.frame.len8_dlc, 0xE);
}

TEST(CandumpLineTest, RejectsMalformedLinesWithAReason) {
  EXPECT_NE(ErrorOf("1700000000.123456 can0 123#00").find("'('"), std::string::npos);
  EXPECT_NE(ErrorOf("(1700000000.12345) can0 123#00").find("6 or 9"), std::string::npos);
  EXPECT_NE(ErrorOf("(17000x0000.123456) can0 123#00").find("non-digit"), std::string::npos);
  EXPECT_NE(ErrorOf("(99999999999.123456) can0 123#00"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456)can0 123#00"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 123"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 1234#00").find("3 (standard) or 8"), std::string::npos);
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 800#00").find("0x7FF"), std::string::npos);
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 80000001#00").find("flag bits"), std::string::npos);
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 12G#00"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 123#001").find("odd"), std::string::npos);
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 123#0X"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 123#112233445566778899").find("more than 8"),
            std::string::npos);
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 123##0112233445566778899").find("invalid CAN FD"),
            std::string::npos);
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 123##"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 20000004##000"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 20000004#R"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 123#R9"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) can0 123#1122_E"), "");
  EXPECT_NE(ErrorOf("(1700000000.123456) averyveryverylonginterfacename 123#00"), "");
  EXPECT_NE(ErrorOf(""), "");
}

TEST(CandumpLineTest, FormatsExactlyLikeCandump) {
  CandumpRecord record;
  record.interface = "can0";
  record.frame.stamp = SensorTime(SensorDuration(1'700'000'000'123'456'789));
  record.frame.id = 0x1AB;
  record.frame.length = 2;
  record.frame.data[0] = 0x0F;
  record.frame.data[1] = 0xA0;
  EXPECT_EQ(*FormatCandumpLine(record), "(1700000000.123456) can0 1AB#0FA0");
  record.frame.stamp = SensorTime(SensorDuration(5'000'001'000));
  record.frame.extended = true;
  record.frame.id = 0x0CF02AE2;
  EXPECT_EQ(*FormatCandumpLine(record), "(0000000005.000001) can0 0CF02AE2#0FA0");
}

TEST(CandumpLineTest, FormatsRemoteErrorAndFdFrames) {
  CanFrame remote;
  remote.id = 0x7FF;
  remote.remote = true;
  EXPECT_EQ(FormatCandumpFrame(remote), "7FF#R");
  remote.length = 3;
  EXPECT_EQ(FormatCandumpFrame(remote), "7FF#R3");
  CanFrame error;
  error.error = true;
  error.id = 0x40;
  error.length = 8;
  EXPECT_EQ(FormatCandumpFrame(error), "20000040#0000000000000000");
  CanFrame fd;
  fd.fd = true;
  fd.fd_flags = CanFrame::kFdBitRateSwitch;
  fd.id = 0x123;
  fd.length = 3;
  fd.data = {0x11, 0x22, 0x33};
  EXPECT_EQ(FormatCandumpFrame(fd), "123##1112233");
  CanFrame dlc;
  dlc.id = 0x1;
  dlc.length = 8;
  dlc.len8_dlc = 0xF;
  EXPECT_EQ(FormatCandumpFrame(dlc), "001#0000000000000000_F");
}

TEST(CandumpLineTest, FormatRejectsUnloggableRecords) {
  CandumpRecord record;
  record.interface = "can0";
  record.frame.stamp = SensorTime(SensorDuration(-1));
  EXPECT_FALSE(FormatCandumpLine(record).has_value());
  record.frame.stamp = SensorTime{};
  record.interface = "can 0";
  EXPECT_FALSE(FormatCandumpLine(record).has_value());
  record.interface = "";
  EXPECT_FALSE(FormatCandumpLine(record).has_value());
}

TEST(CandumpLineTest, FormatThenParseRoundTrips) {
  for (const char* line :
       {"(1700000000.123456) can0 123#DEADBEEF", "(0000000000.000000) vcan1 00000001#",
        "(1700000000.000001) can0 12345678##3"
        "00112233445566778899AABB",
        "(1700000000.999999) can0 7FF#R8", "(1700000000.500000) can0 20000004#0004000000000000"}) {
    EXPECT_EQ(*FormatCandumpLine(Parse(line)), line);
  }
}

}  // namespace
}  // namespace wsdf::can
