#include "drivers/can/can_frame_bytes.h"

#include <linux/can.h>

#include <cstring>

#include <gtest/gtest.h>

namespace wsdf::can {
namespace {

std::vector<std::uint8_t> Image(const void* raw, std::size_t size) {
  std::vector<std::uint8_t> bytes(size);
  std::memcpy(bytes.data(), raw, size);
  return bytes;
}

TEST(CanFrameBytesTest, DecodesClassicExtendedFrame) {
  struct can_frame raw {};
  raw.can_id = 0x0CF02AE2 | CAN_EFF_FLAG;
  raw.len = 2;
  raw.data[0] = 0x00;
  raw.data[1] = 0x7D;
  std::string error;
  const std::optional<CanFrame> frame = CanFrameFromBytes(Image(&raw, sizeof raw), &error);
  ASSERT_TRUE(frame.has_value()) << error;
  EXPECT_TRUE(frame->extended);
  EXPECT_FALSE(frame->fd);
  EXPECT_EQ(frame->id, 0x0CF02AE2u);
  EXPECT_EQ(frame->length, 2);
  EXPECT_EQ(frame->data[1], 0x7D);
}

TEST(CanFrameBytesTest, DecodesFdFrameAndErrorFlag) {
  struct canfd_frame fd {};
  fd.can_id = 0x123;
  fd.len = 12;
  fd.flags = CANFD_BRS | CANFD_FDF;
  fd.data[11] = 0xAA;
  std::string error;
  const std::optional<CanFrame> frame = CanFrameFromBytes(Image(&fd, sizeof fd), &error);
  ASSERT_TRUE(frame.has_value()) << error;
  EXPECT_TRUE(frame->fd);
  EXPECT_EQ(frame->fd_flags, CanFrame::kFdBitRateSwitch);
  EXPECT_EQ(frame->data[11], 0xAA);
  struct can_frame error_frame {};
  error_frame.can_id = CAN_ERR_FLAG | 0x40;
  error_frame.len = 8;
  EXPECT_TRUE(CanFrameFromBytes(Image(&error_frame, sizeof error_frame), &error)->error);
}

TEST(CanFrameBytesTest, RejectsBadSizesAndLengths) {
  std::string error;
  EXPECT_FALSE(CanFrameFromBytes(std::vector<std::uint8_t>(15), &error).has_value());
  EXPECT_NE(error.find("15 bytes"), std::string::npos);
  struct can_frame classic {};
  classic.len = 9;
  EXPECT_FALSE(CanFrameFromBytes(Image(&classic, sizeof classic), &error).has_value());
  struct canfd_frame fd {};
  fd.len = 13;
  EXPECT_FALSE(CanFrameFromBytes(Image(&fd, sizeof fd), &error).has_value());
}

TEST(CanFrameBytesTest, EncodeDecodeRoundTrips) {
  CanFrame frame;
  frame.id = 0x1ABCDEF0 & CanFrame::kExtendedIdMask;
  frame.extended = true;
  frame.length = 8;
  frame.len8_dlc = 12;
  frame.data = {1, 2, 3, 4, 5, 6, 7, 8};
  std::string error;
  const std::vector<std::uint8_t> bytes = CanFrameToBytes(frame);
  EXPECT_EQ(bytes.size(), CAN_MTU);
  const CanFrame back = *CanFrameFromBytes(bytes, &error);
  EXPECT_EQ(back.id, frame.id);
  EXPECT_EQ(back.len8_dlc, 12);
  EXPECT_EQ(back.data, frame.data);
  frame.fd = true;
  frame.length = 64;
  EXPECT_EQ(CanFrameToBytes(frame).size(), CANFD_MTU);
  EXPECT_TRUE(CanFrameFromBytes(CanFrameToBytes(frame), &error)->fd);
}

}  // namespace
}  // namespace wsdf::can
