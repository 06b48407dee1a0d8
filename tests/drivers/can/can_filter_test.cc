#include "drivers/can/can_filter.h"

#include <linux/can.h>

#include <gtest/gtest.h>

#include "tests/drivers/can/can_test_maps.h"

namespace wsdf::can {
namespace {

TEST(CanFilterTest, OneExactFilterPerMappedMessage) {
  const std::vector<CanFilter> filters = FiltersForMap(testing::TestMap());
  ASSERT_EQ(filters.size(), 4u);
  EXPECT_EQ(filters[0].can_id, 0x0CF02AE2u | CAN_EFF_FLAG);
  EXPECT_EQ(filters[0].mask, CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_EFF_MASK);
  EXPECT_EQ(filters[1].can_id, 0x181u);
  EXPECT_EQ(filters[1].mask, 0xC00007FFu);  // The ros2_socketcan standard-id mask.
  EXPECT_FALSE(filters[1].inverted);
}

}  // namespace
}  // namespace wsdf::can
