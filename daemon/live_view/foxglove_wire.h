#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace wsdf::daemon {

/// The binary and handshake parts of the Foxglove WebSocket protocol (foxglove.websocket.v1, the same wire
/// format under its newer name foxglove.sdk.v1; https://github.com/foxglove/ws-protocol). Little-endian.
inline constexpr std::string_view kFoxgloveSubprotocolV1 = "foxglove.websocket.v1";
inline constexpr std::string_view kFoxgloveSubprotocolSdkV1 = "foxglove.sdk.v1";

/// The subprotocol to answer a client that sent `offered` (its Sec-WebSocket-Protocol header: a
/// comma-separated list): the first of the two Foxglove names it lists; nullopt when it lists neither.
std::optional<std::string> ChooseFoxgloveSubprotocol(std::string_view offered);

inline constexpr std::uint8_t kOpMessageData = 0x01;          ///< server → client
inline constexpr std::uint8_t kOpServiceCallRequest = 0x02;   ///< client → server
inline constexpr std::uint8_t kOpServiceCallResponse = 0x03;  ///< server → client

/// The 13 bytes before a message's payload: opcode 0x01, uint32 subscription id, uint64 timestamp (ns).
using MessageDataHeader = std::array<char, 13>;
MessageDataHeader EncodeMessageDataHeader(std::uint32_t subscription_id, std::uint64_t timestamp_ns);

/// A client's service call: opcode 0x02, uint32 service id, uint32 call id, uint32 encoding length, the
/// encoding (e.g. "json"), the request payload.
struct ServiceCallRequest {
  std::uint32_t service_id = 0;
  std::uint32_t call_id = 0;
  std::string encoding;
  std::string payload;
};

/// Parses a binary client frame as a service call. nullopt with `*error` set for anything else (another
/// opcode, a frame too short for its fields, an encoding length past the end).
std::optional<ServiceCallRequest> ParseServiceCallRequest(std::span<const std::uint8_t> frame,
                                                          std::string* error);

/// The server's reply to a call: opcode 0x03 and the same layout as the request.
std::string EncodeServiceCallResponse(std::uint32_t service_id, std::uint32_t call_id,
                                      std::string_view encoding, std::string_view payload);

}  // namespace wsdf::daemon
