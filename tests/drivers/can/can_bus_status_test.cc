#include "drivers/can/can_bus_status.h"

#include <linux/can/error.h>

#include <gtest/gtest.h>

namespace wsdf::can {
namespace {

CanFrame ErrorFrame(std::uint32_t error_class, std::uint8_t controller_detail = 0) {
  CanFrame frame;
  frame.error = true;
  frame.id = error_class;
  frame.length = CAN_ERR_DLC;
  frame.data[1] = controller_detail;
  return frame;
}

TEST(CanBusStatusTest, FollowsWarningPassiveBusOffAndRestart) {
  CanBusStatusTracker tracker;
  EXPECT_EQ(tracker.state(), CanBusState::kErrorActive);
  tracker.Update(ErrorFrame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING));
  EXPECT_EQ(tracker.state(), CanBusState::kErrorWarning);
  tracker.Update(ErrorFrame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE));
  EXPECT_EQ(tracker.state(), CanBusState::kErrorPassive);
  tracker.Update(ErrorFrame(CAN_ERR_BUSOFF));
  EXPECT_EQ(tracker.state(), CanBusState::kBusOff);
  EXPECT_EQ(CanBusStateName(tracker.state()), "bus-off");
  tracker.Update(ErrorFrame(CAN_ERR_RESTARTED));
  EXPECT_EQ(tracker.state(), CanBusState::kErrorActive);
  EXPECT_EQ(tracker.stats().error_frames, 4u);
  EXPECT_EQ(tracker.stats().bus_off, 1u);
  EXPECT_EQ(tracker.stats().restarts, 1u);
}

TEST(CanBusStatusTest, CountsErrorClasses) {
  CanBusStatusTracker tracker;
  tracker.Update(ErrorFrame(CAN_ERR_PROT | CAN_ERR_BUSERROR | CAN_ERR_ACK));
  tracker.Update(ErrorFrame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW));
  tracker.Update(ErrorFrame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE));
  EXPECT_EQ(tracker.stats().protocol_violations, 1u);
  EXPECT_EQ(tracker.stats().bus_errors, 1u);
  EXPECT_EQ(tracker.stats().no_ack, 1u);
  EXPECT_EQ(tracker.stats().controller_overflows, 1u);
  EXPECT_EQ(tracker.state(), CanBusState::kErrorActive);
}

TEST(CanBusStatusTest, IgnoresDataFrames) {
  CanBusStatusTracker tracker;
  CanFrame data;
  data.id = CAN_ERR_BUSOFF;
  EXPECT_FALSE(tracker.Update(data));
  EXPECT_EQ(tracker.state(), CanBusState::kErrorActive);
  EXPECT_EQ(tracker.stats().error_frames, 0u);
}

}  // namespace
}  // namespace wsdf::can
