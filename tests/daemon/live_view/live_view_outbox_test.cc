#include "daemon/live_view/live_view_outbox.h"

#include <memory>
#include <string>

#include <gtest/gtest.h>

namespace wsdf::daemon {
namespace {

OutgoingFrame Frame(const std::string& text, bool binary = true) {
  return OutgoingFrame{binary, "h", std::make_shared<const std::string>(text)};
}

std::string NextText(LiveViewOutbox& outbox) {
  const std::optional<OutgoingFrame> frame = outbox.Next();
  return frame ? *frame->payload : "<none>";
}

TEST(LiveViewOutbox, ControlMessagesGoFirstInOrder) {
  LiveViewOutbox outbox(1024);
  outbox.OfferLatest(1, Frame("pose"));
  ASSERT_TRUE(outbox.PushControl(Frame("serverInfo", false)));
  ASSERT_TRUE(outbox.PushControl(Frame("advertise", false)));
  EXPECT_EQ(NextText(outbox), "serverInfo");
  EXPECT_EQ(NextText(outbox), "advertise");
  EXPECT_EQ(NextText(outbox), "pose");
  EXPECT_EQ(NextText(outbox), "<none>");
  EXPECT_TRUE(outbox.empty());
}

TEST(LiveViewOutbox, ADataKeyHoldsOnlyItsLatestMessage) {
  LiveViewOutbox outbox(1024);
  for (int i = 0; i < 1000; ++i) outbox.OfferLatest(4, Frame("pose " + std::to_string(i)));
  outbox.OfferLatest(8, Frame("map"));
  outbox.OfferLatest(4, Frame("pose last"));
  EXPECT_EQ(outbox.data_slots(), 2u);
  EXPECT_EQ(outbox.replaced(), 1000u);
  EXPECT_EQ(NextText(outbox), "pose last");  // Replaced in place: still the oldest slot.
  EXPECT_EQ(NextText(outbox), "map");
  EXPECT_TRUE(outbox.empty());
}

TEST(LiveViewOutbox, ControlQueueIsBoundedInBytes) {
  LiveViewOutbox outbox(100);
  EXPECT_TRUE(outbox.PushControl(Frame(std::string(60, 'a'), false)));  // 61 bytes with the header
  EXPECT_FALSE(outbox.PushControl(Frame(std::string(60, 'b'), false)));
  EXPECT_EQ(outbox.control_bytes(), 61u);
  EXPECT_EQ(NextText(outbox), std::string(60, 'a'));
  EXPECT_EQ(outbox.control_bytes(), 0u);
  EXPECT_TRUE(outbox.PushControl(Frame(std::string(60, 'b'), false)));
}

TEST(LiveViewOutbox, RemoveGroupDropsOneSubscriptionsParts) {
  LiveViewOutbox outbox(1024);
  outbox.OfferLatest(2 * 4 + 0, Frame("tf a"));
  outbox.OfferLatest(2 * 4 + 1, Frame("tf b"));
  outbox.OfferLatest(3 * 4 + 0, Frame("pose"));
  outbox.RemoveGroup(2, 4);
  EXPECT_EQ(outbox.data_slots(), 1u);
  EXPECT_EQ(NextText(outbox), "pose");
}

}  // namespace
}  // namespace wsdf::daemon
