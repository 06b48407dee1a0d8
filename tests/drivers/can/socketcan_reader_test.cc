#include "drivers/can/socketcan_reader.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <ctime>

#include <gtest/gtest.h>

#include "drivers/can/can_frame_bytes.h"

namespace wsdf::can {
namespace {

SensorTime RealtimeNow() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return SensorTime(SensorDuration(std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec));
}

/// A SOCK_SEQPACKET socketpair: the reader owns one end, the test writes frame images into the other.
class SocketCanReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    int fds[2];
    ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0) << std::strerror(errno);
    reader_ = std::make_unique<SocketCanReader>(fds[0]);
    peer_ = fds[1];
  }
  void TearDown() override {
    if (peer_ >= 0) close(peer_);
  }
  void Send(const void* bytes, std::size_t size) {
    ASSERT_EQ(send(peer_, bytes, size, 0), static_cast<ssize_t>(size)) << std::strerror(errno);
  }

  std::unique_ptr<SocketCanReader> reader_;
  int peer_ = -1;
};

TEST_F(SocketCanReaderTest, ReadsClassicFrameWithKernelTimestamp) {
  struct can_frame raw {};
  raw.can_id = 0x181;
  raw.len = 4;
  raw.data[0] = 0x01;
  raw.data[1] = 0xF4;
  const SensorTime before = RealtimeNow();
  Send(&raw, sizeof raw);
  CanFrame frame;
  std::string error;
  ASSERT_EQ(reader_->Read(&frame, 1000, &error), CanReadStatus::kFrame) << error;
  const SensorTime after = RealtimeNow();
  EXPECT_EQ(frame.id, 0x181u);
  EXPECT_EQ(frame.length, 4);
  EXPECT_EQ(frame.data[1], 0xF4);
  EXPECT_GE(frame.stamp, before);
  EXPECT_LE(frame.stamp, after);
  EXPECT_EQ(reader_->stats().frames, 1u);
  EXPECT_EQ(reader_->stats().without_kernel_stamp, 0u);  // AF_UNIX honours SO_TIMESTAMPNS too.
}

TEST_F(SocketCanReaderTest, DispatchesOnSizeForFdFrames) {
  struct canfd_frame raw {};
  raw.can_id = 0x12345678 | CAN_EFF_FLAG;
  raw.len = 64;
  raw.flags = CANFD_BRS | CANFD_FDF;
  raw.data[63] = 0x5A;
  Send(&raw, sizeof raw);
  CanFrame frame;
  std::string error;
  ASSERT_EQ(reader_->Read(&frame, 1000, &error), CanReadStatus::kFrame) << error;
  EXPECT_TRUE(frame.fd);
  EXPECT_TRUE(frame.extended);
  EXPECT_EQ(frame.id, 0x12345678u);
  EXPECT_EQ(frame.data[63], 0x5A);
  EXPECT_EQ(reader_->stats().fd_frames, 1u);
}

TEST_F(SocketCanReaderTest, ErrorFramesUpdateTheBusState) {
  struct can_frame raw {};
  raw.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  raw.len = CAN_ERR_DLC;
  raw.data[1] = CAN_ERR_CRTL_RX_PASSIVE;
  Send(&raw, sizeof raw);
  raw.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  raw.data[1] = 0;
  Send(&raw, sizeof raw);
  CanFrame frame;
  std::string error;
  ASSERT_EQ(reader_->Read(&frame, 1000, &error), CanReadStatus::kFrame);
  EXPECT_EQ(reader_->bus_state(), CanBusState::kErrorPassive);
  ASSERT_EQ(reader_->Read(&frame, 1000, &error), CanReadStatus::kFrame);
  EXPECT_TRUE(frame.error);
  EXPECT_EQ(reader_->bus_state(), CanBusState::kBusOff);
  EXPECT_EQ(reader_->stats().error_frames, 2u);
}

TEST_F(SocketCanReaderTest, RejectsDatagramsOfTheWrongSize) {
  const std::uint8_t junk[20] = {};
  Send(junk, sizeof junk);
  const std::uint8_t huge[200] = {};
  Send(huge, sizeof huge);
  struct can_frame bad_length {};
  bad_length.len = 12;
  Send(&bad_length, sizeof bad_length);
  CanFrame frame;
  std::string error;
  EXPECT_EQ(reader_->Read(&frame, 1000, &error), CanReadStatus::kRejected);
  EXPECT_NE(error.find("20 bytes"), std::string::npos) << error;
  EXPECT_EQ(reader_->Read(&frame, 1000, &error), CanReadStatus::kRejected);
  EXPECT_EQ(reader_->Read(&frame, 1000, &error), CanReadStatus::kRejected);
  EXPECT_EQ(reader_->stats().rejected, 3u);
  EXPECT_EQ(reader_->stats().frames, 0u);
}

TEST_F(SocketCanReaderTest, TimesOutWhenNothingArrivesAndReportsClose) {
  CanFrame frame;
  std::string error;
  EXPECT_EQ(reader_->Read(&frame, 0, &error), CanReadStatus::kTimeout);
  close(peer_);
  peer_ = -1;
  EXPECT_EQ(reader_->Read(&frame, 1000, &error), CanReadStatus::kClosed);
}

TEST_F(SocketCanReaderTest, WriteSendsTheFrameImage) {
  CanFrame frame;
  frame.id = 0x185;
  frame.length = 3;
  frame.data[0] = 0x30;
  std::string error;
  ASSERT_TRUE(reader_->Write(frame, &error)) << error;
  std::uint8_t buffer[100];
  ASSERT_EQ(recv(peer_, buffer, sizeof buffer, 0), static_cast<ssize_t>(CAN_MTU));
  struct can_frame raw;
  std::memcpy(&raw, buffer, sizeof raw);
  EXPECT_EQ(raw.can_id, 0x185u);
  EXPECT_EQ(raw.data[0], 0x30);
}

TEST(SocketCanReaderOpenTest, OpenFailsWithAMessageWhenTheSocketCannotBeBound) {
  // Without AF_CAN the socket call fails (EAFNOSUPPORT); with it, the interface does not exist.
  SocketCanOptions options;
  options.interface = "wsdfnope0";
  std::string error;
  EXPECT_EQ(SocketCanReader::Open(options, &error), nullptr);
  EXPECT_FALSE(error.empty());
}

TEST(SocketCanOptionsTest, ValidateRejectsBadOptions) {
  EXPECT_EQ(SocketCanOptions{}.Validate(), "");
  SocketCanOptions options;
  options.interface = "";
  EXPECT_NE(options.Validate(), "");
  options.interface = "a-name-too-long-for-ifnamsiz";
  EXPECT_NE(options.Validate(), "");
  options = SocketCanOptions{};
  options.filters.resize(513);
  EXPECT_NE(options.Validate(), "");
  options = SocketCanOptions{};
  options.receive_buffer_bytes = -1;
  EXPECT_NE(options.Validate(), "");
}

}  // namespace
}  // namespace wsdf::can
