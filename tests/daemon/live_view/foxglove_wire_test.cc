#include "daemon/live_view/foxglove_wire.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf::daemon {
namespace {

std::vector<std::uint8_t> Bytes(const std::string& text) { return {text.begin(), text.end()}; }

TEST(ChooseFoxgloveSubprotocol, AnswersTheFoxgloveNameTheClientOfferedFirst) {
  EXPECT_EQ(ChooseFoxgloveSubprotocol("foxglove.websocket.v1"), "foxglove.websocket.v1");
  EXPECT_EQ(ChooseFoxgloveSubprotocol("foxglove.sdk.v1"), "foxglove.sdk.v1");
  EXPECT_EQ(ChooseFoxgloveSubprotocol("foxglove.sdk.v1, foxglove.websocket.v1"), "foxglove.sdk.v1");
  EXPECT_EQ(ChooseFoxgloveSubprotocol("mqtt,  foxglove.websocket.v1 "), "foxglove.websocket.v1");
}

TEST(ChooseFoxgloveSubprotocol, RefusesAnOfferWithNeither) {
  EXPECT_FALSE(ChooseFoxgloveSubprotocol(""));
  EXPECT_FALSE(ChooseFoxgloveSubprotocol("mqtt"));
  EXPECT_FALSE(ChooseFoxgloveSubprotocol("foxglove.websocket.v2, foxglove.websocket.v1x"));
  EXPECT_FALSE(ChooseFoxgloveSubprotocol(",,"));
}

TEST(MessageDataHeader, IsOpcodeSubscriptionAndTimestampLittleEndian) {
  const MessageDataHeader header = EncodeMessageDataHeader(0x04030201u, 0x0c0b0a0908070605ull);
  const std::vector<std::uint8_t> expected = {1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  ASSERT_EQ(header.size(), expected.size());
  for (std::size_t i = 0; i < header.size(); ++i)
    EXPECT_EQ(static_cast<std::uint8_t>(header[i]), expected[i]) << i;
}

TEST(ServiceCall, RequestRoundTripsThroughTheResponseLayout) {
  // A response has the request's layout with opcode 3: turn one into a request and parse it.
  std::string frame = EncodeServiceCallResponse(7, 0x01020304u, "json", R"({"x":1})");
  ASSERT_EQ(frame.size(), 13u + 4u + 7u);
  EXPECT_EQ(frame[0], '\x03');
  frame[0] = '\x02';
  std::string error;
  const auto request = ParseServiceCallRequest(Bytes(frame), &error);
  ASSERT_TRUE(request) << error;
  EXPECT_EQ(request->service_id, 7u);
  EXPECT_EQ(request->call_id, 0x01020304u);
  EXPECT_EQ(request->encoding, "json");
  EXPECT_EQ(request->payload, R"({"x":1})");
}

TEST(ServiceCall, EmptyPayloadIsAllowed) {
  std::string frame = EncodeServiceCallResponse(1, 2, "json", "");
  frame[0] = '\x02';
  std::string error;
  const auto request = ParseServiceCallRequest(Bytes(frame), &error);
  ASSERT_TRUE(request) << error;
  EXPECT_TRUE(request->payload.empty());
}

TEST(ServiceCall, MalformedRequestsAreRejectedWithAReason) {
  std::string error;
  EXPECT_FALSE(ParseServiceCallRequest({}, &error));
  EXPECT_NE(error.find("empty"), std::string::npos);
  EXPECT_FALSE(ParseServiceCallRequest(Bytes(std::string("\x01\x00\x00\x00\x00", 5)), &error));
  EXPECT_NE(error.find("opcode 1"), std::string::npos);
  EXPECT_FALSE(ParseServiceCallRequest(Bytes(std::string("\x02\x01\x00\x00\x00\x02\x00", 7)), &error));
  EXPECT_NE(error.find("shorter"), std::string::npos);
  std::string frame = EncodeServiceCallResponse(1, 2, "json", "{}");
  frame[0] = '\x02';
  frame[9] = '\x7f';  // Encoding length 127, past the end.
  EXPECT_FALSE(ParseServiceCallRequest(Bytes(frame), &error));
  EXPECT_NE(error.find("past the end"), std::string::npos);
  frame[9] = '\xff';
  frame[10] = frame[11] = frame[12] = '\xff';  // 0xffffffff must not overflow the bound check.
  EXPECT_FALSE(ParseServiceCallRequest(Bytes(frame), &error));
}

}  // namespace
}  // namespace wsdf::daemon
