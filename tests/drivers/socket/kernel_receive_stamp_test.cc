#include "drivers/socket/kernel_receive_stamp.h"

#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <thread>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

SensorTime Now() {
  return SensorTime(
      std::chrono::duration_cast<SensorDuration>(std::chrono::system_clock::now().time_since_epoch()));
}

/// Reads one datagram from `fd` with its control messages.
std::optional<SensorTime> ReceiveStamp(int fd) {
  std::array<std::uint8_t, 16> payload{};
  iovec data{payload.data(), payload.size()};
  alignas(cmsghdr) std::array<std::uint8_t, 128> control{};
  msghdr message{};
  message.msg_iov = &data;
  message.msg_iovlen = 1;
  message.msg_control = control.data();
  message.msg_controllen = control.size();
  EXPECT_GT(recvmsg(fd, &message, 0), 0);
  return ReadKernelReceiveStamp(message);
}

class SocketPair : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(socketpair(AF_UNIX, SOCK_DGRAM, 0, fds_.data()), 0); }
  void TearDown() override {
    close(fds_[0]);
    close(fds_[1]);
  }
  std::array<int, 2> fds_{-1, -1};
};

TEST_F(SocketPair, ADatagramThatWaitedKeepsItsArrivalTime) {
  ASSERT_TRUE(EnableKernelReceiveStamps(fds_[1]));
  const SensorTime sent = Now();
  ASSERT_EQ(send(fds_[0], "x", 1, 0), 1);
  // The reader is late (descheduled, busy): the stamp is still the time the datagram arrived.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const SensorTime read = Now();
  const std::optional<SensorTime> stamp = ReceiveStamp(fds_[1]);
  ASSERT_TRUE(stamp.has_value());
  EXPECT_GE(*stamp, sent - std::chrono::milliseconds(1));
  // The sleep alone puts `read` 300 ms after `sent`; a stamp taken at the read would be there.
  EXPECT_LT(*stamp, read - std::chrono::milliseconds(150));
}

TEST_F(SocketPair, NoStampWithoutTheOption) {
  ASSERT_EQ(send(fds_[0], "x", 1, 0), 1);
  EXPECT_FALSE(ReceiveStamp(fds_[1]).has_value());
}

TEST(KernelReceiveStampTest, AMessageWithoutControlDataHasNoStamp) {
  msghdr message{};
  EXPECT_FALSE(ReadKernelReceiveStamp(message).has_value());
}

TEST(KernelReceiveStampTest, AShortTimestampPayloadIsIgnored) {
  // An SCM_TIMESTAMPNS whose length covers only 4 bytes of the timespec: no stamp, nothing read past it.
  alignas(cmsghdr) std::array<std::uint8_t, CMSG_SPACE(sizeof(timespec))> control{};
  msghdr message{};
  message.msg_control = control.data();
  message.msg_controllen = control.size();
  cmsghdr* header = CMSG_FIRSTHDR(&message);
  ASSERT_NE(header, nullptr);
  header->cmsg_level = SOL_SOCKET;
  header->cmsg_type = SCM_TIMESTAMPNS;
  header->cmsg_len = CMSG_LEN(4);
  EXPECT_FALSE(ReadKernelReceiveStamp(message).has_value());
  header->cmsg_len = CMSG_LEN(sizeof(timespec));
  const timespec ts{.tv_sec = 12, .tv_nsec = 34};
  std::memcpy(CMSG_DATA(header), &ts, sizeof ts);
  ASSERT_TRUE(ReadKernelReceiveStamp(message).has_value());
  EXPECT_EQ(ReadKernelReceiveStamp(message)->time_since_epoch().count(), 12'000'000'034);
}

}  // namespace
}  // namespace wsdf
