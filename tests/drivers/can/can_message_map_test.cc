#include "drivers/can/can_message_map.h"

#include <gtest/gtest.h>

#include "tests/drivers/can/can_test_maps.h"

namespace wsdf::can {
namespace {

using testing::TestMap;

TEST(CanMessageMapTest, TestMapIsValidAndSearchable) {
  const CanMessageMap map = TestMap();
  EXPECT_EQ(map.Validate(), "");
  ASSERT_NE(map.Find(0x0CF02AE2, true), nullptr);
  EXPECT_EQ(map.Find(0x0CF02AE2, true)->Kind(), MessageKind::kImu);
  EXPECT_EQ(map.Find(0x181, false)->Kind(), MessageKind::kWheel);
  EXPECT_EQ(map.Find(0x181, true), nullptr);  // Same number, other id space.
  EXPECT_EQ(map.FindByName("steering_angle")->id, 0x185u);
  EXPECT_EQ(map.FindByName("nope"), nullptr);
}

TEST(CanMessageMapTest, RejectsDuplicateIdsAndNames) {
  CanMessageMap map = TestMap();
  map.messages[2].id = 0x181;
  EXPECT_NE(map.Validate().find("id used by another message"), std::string::npos);
  map = TestMap();
  map.messages[2].name = "rear_wheel_speeds";
  EXPECT_NE(map.Validate().find("duplicate message name"), std::string::npos);
}

TEST(CanMessageMapTest, RejectsBadMessages) {
  CanMessageSpec message = TestMap().messages[1];
  message.id = 0x800;
  EXPECT_NE(message.Validate().find("0x7FF"), std::string::npos);
  message = TestMap().messages[1];
  message.length = 9;
  EXPECT_NE(message.Validate(), "");
  message.fd = true;
  message.length = 12;
  EXPECT_EQ(message.Validate(), "");
  message.length = 13;
  EXPECT_NE(message.Validate(), "");
  message = TestMap().messages[1];
  message.timeout_s = 0.0;
  EXPECT_NE(message.Validate(), "");
  message = TestMap().messages[1];
  message.signals.push_back(TestMap().messages[0].signals[0]);
  EXPECT_NE(message.Validate().find("mixes"), std::string::npos);
  message = TestMap().messages[1];
  message.signals[1].target = SignalTarget::kWheelLeftSpeed;
  EXPECT_NE(message.Validate().find("two signals fill"), std::string::npos);
  message = TestMap().messages[1];
  message.signals.clear();
  EXPECT_NE(message.Validate(), "");
}

}  // namespace
}  // namespace wsdf::can
