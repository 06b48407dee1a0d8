#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "drivers/can/socketcan_reader.h"

// Runs against a real virtual CAN interface (vcan0) where the kernel has AF_CAN:
//   modprobe vcan && ip link add dev vcan0 type vcan && ip link set vcan0 mtu 72 up
// Skips elsewhere, unless WSDF_REQUIRE_VCAN=1 makes a missing vcan0 a failure (for capable CI).

namespace wsdf::can {
namespace {

bool VcanRequired() {
  const char* value = std::getenv("WSDF_REQUIRE_VCAN");
  return value != nullptr && std::string(value) == "1";
}

class SocketCanVcanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SocketCanOptions options;
    options.interface = "vcan0";
    std::string error;
    reader_ = SocketCanReader::Open(options, &error);
    writer_ = SocketCanReader::Open(options, &error);
    if (reader_ == nullptr || writer_ == nullptr) {
      if (VcanRequired()) FAIL() << "WSDF_REQUIRE_VCAN=1 but vcan0 is unusable: " << error;
      GTEST_SKIP() << "vcan0 unavailable (" << error << "); set WSDF_REQUIRE_VCAN=1 to make this fail";
    }
  }

  std::unique_ptr<SocketCanReader> reader_;
  std::unique_ptr<SocketCanReader> writer_;
};

TEST_F(SocketCanVcanTest, ReceivesAFrameSentOnTheBusWithAKernelStamp) {
  CanFrame sent;
  sent.id = 0x0CF02AE2;
  sent.extended = true;
  sent.length = 8;
  sent.data = {0x00, 0x7D, 0x00, 0x7D, 0x00, 0x7D, 0x00, 0x00};
  std::string error;
  ASSERT_TRUE(writer_->Write(sent, &error)) << error;
  CanFrame received;
  ASSERT_EQ(reader_->Read(&received, 2000, &error), CanReadStatus::kFrame) << error;
  EXPECT_EQ(received.id, sent.id);
  EXPECT_TRUE(received.extended);
  EXPECT_EQ(received.data, sent.data);
  EXPECT_EQ(reader_->stats().without_kernel_stamp, 0u);
}

TEST_F(SocketCanVcanTest, FiltersDropUnmappedIds) {
  SocketCanOptions options;
  options.interface = "vcan0";
  options.filters = {CanFilter{.can_id = 0x181, .mask = 0xC00007FF, .inverted = false}};
  std::string error;
  const std::unique_ptr<SocketCanReader> filtered = SocketCanReader::Open(options, &error);
  ASSERT_NE(filtered, nullptr) << error;
  CanFrame other;
  other.id = 0x182;
  CanFrame mapped;
  mapped.id = 0x181;
  ASSERT_TRUE(writer_->Write(other, &error)) << error;
  ASSERT_TRUE(writer_->Write(mapped, &error)) << error;
  CanFrame received;
  ASSERT_EQ(filtered->Read(&received, 2000, &error), CanReadStatus::kFrame) << error;
  EXPECT_EQ(received.id, 0x181u);
}

}  // namespace
}  // namespace wsdf::can
