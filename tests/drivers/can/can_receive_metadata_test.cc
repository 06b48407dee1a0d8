#include "drivers/can/can_receive_metadata.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <cstring>
#include <ctime>

#include <gtest/gtest.h>

namespace wsdf::can {
namespace {

/// Builds a control buffer holding the given cmsgs, as the kernel would.
class ControlBuffer {
 public:
  template <typename T>
  void Add(int level, int type, const T& payload) {
    const std::size_t offset = bytes_.size();
    bytes_.resize(offset + CMSG_SPACE(sizeof(T)));
    cmsghdr header{};
    header.cmsg_len = CMSG_LEN(sizeof(T));
    header.cmsg_level = level;
    header.cmsg_type = type;
    std::memcpy(bytes_.data() + offset, &header, sizeof header);
    std::memcpy(bytes_.data() + offset + CMSG_LEN(0), &payload, sizeof(T));
  }
  msghdr Message() {
    msghdr message{};
    message.msg_control = bytes_.data();
    message.msg_controllen = bytes_.size();
    return message;
  }

 private:
  std::vector<std::uint8_t> bytes_;  // operator new aligns it for cmsghdr.
};

TEST(CanReceiveMetadataTest, ReadsNanosecondStampAndDropCounter) {
  ControlBuffer control;
  control.Add(SOL_SOCKET, SCM_TIMESTAMPNS, timespec{.tv_sec = 1'700'000'000, .tv_nsec = 123'456'789});
  control.Add(SOL_SOCKET, SO_RXQ_OVFL, std::uint32_t{17});
  const CanReceiveMetadata metadata = ParseCanReceiveMetadata(control.Message());
  ASSERT_TRUE(metadata.stamp.has_value());
  EXPECT_EQ(metadata.stamp->time_since_epoch().count(), 1'700'000'000'123'456'789);
  EXPECT_EQ(metadata.drop_count, 17u);
}

TEST(CanReceiveMetadataTest, FallsBackToMicrosecondStamp) {
  ControlBuffer control;
  control.Add(SOL_SOCKET, SCM_TIMESTAMP, timeval{.tv_sec = 10, .tv_usec = 5});
  const CanReceiveMetadata metadata = ParseCanReceiveMetadata(control.Message());
  EXPECT_EQ(metadata.stamp->time_since_epoch().count(), 10'000'005'000);
  EXPECT_FALSE(metadata.drop_count.has_value());
}

TEST(CanReceiveMetadataTest, IgnoresUnknownAndShortControlMessages) {
  ControlBuffer control;
  control.Add(SOL_SOCKET, SO_RXQ_OVFL, std::uint16_t{3});  // Too short for the u32 counter.
  control.Add(IPPROTO_IP, 1, std::uint32_t{99});
  const CanReceiveMetadata metadata = ParseCanReceiveMetadata(control.Message());
  EXPECT_FALSE(metadata.stamp.has_value());
  EXPECT_FALSE(metadata.drop_count.has_value());
  msghdr empty{};
  empty.msg_flags = MSG_DONTROUTE;
  EXPECT_TRUE(ParseCanReceiveMetadata(empty).local_origin);
}

}  // namespace
}  // namespace wsdf::can
