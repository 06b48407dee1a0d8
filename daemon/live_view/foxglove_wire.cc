#include "daemon/live_view/foxglove_wire.h"

#include <cstddef>

namespace wsdf::daemon {
namespace {

std::string_view Trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

template <typename T>
void PutLittleEndian(T value, char* out) {
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    out[i] = static_cast<char>(static_cast<std::uint8_t>(value >> (8 * i)));
  }
}

std::uint32_t GetUint32(std::span<const std::uint8_t> bytes, std::size_t offset) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) value |= static_cast<std::uint32_t>(bytes[offset + i]) << (8 * i);
  return value;
}

}  // namespace

std::optional<std::string> ChooseFoxgloveSubprotocol(std::string_view offered) {
  while (!offered.empty()) {
    const std::size_t comma = offered.find(',');
    const std::string_view token = Trim(offered.substr(0, comma));
    if (token == kFoxgloveSubprotocolV1 || token == kFoxgloveSubprotocolSdkV1) return std::string(token);
    if (comma == std::string_view::npos) break;
    offered.remove_prefix(comma + 1);
  }
  return std::nullopt;
}

MessageDataHeader EncodeMessageDataHeader(std::uint32_t subscription_id, std::uint64_t timestamp_ns) {
  MessageDataHeader header{};
  header[0] = static_cast<char>(kOpMessageData);
  PutLittleEndian(subscription_id, header.data() + 1);
  PutLittleEndian(timestamp_ns, header.data() + 5);
  return header;
}

std::optional<ServiceCallRequest> ParseServiceCallRequest(std::span<const std::uint8_t> frame,
                                                          std::string* error) {
  constexpr std::size_t kFixedBytes = 1 + 4 + 4 + 4;
  if (frame.empty() || frame[0] != kOpServiceCallRequest) {
    *error = frame.empty() ? "empty binary message" : "unsupported binary opcode " + std::to_string(frame[0]);
    return std::nullopt;
  }
  if (frame.size() < kFixedBytes) {
    *error = "service call request shorter than its 13-byte header";
    return std::nullopt;
  }
  ServiceCallRequest request;
  request.service_id = GetUint32(frame, 1);
  request.call_id = GetUint32(frame, 5);
  const std::uint32_t encoding_bytes = GetUint32(frame, 9);
  if (encoding_bytes > frame.size() - kFixedBytes) {
    *error = "service call request: encoding length past the end of the message";
    return std::nullopt;
  }
  const auto* text = reinterpret_cast<const char*>(frame.data());
  request.encoding.assign(text + kFixedBytes, encoding_bytes);
  request.payload.assign(text + kFixedBytes + encoding_bytes, frame.size() - kFixedBytes - encoding_bytes);
  return request;
}

std::string EncodeServiceCallResponse(std::uint32_t service_id, std::uint32_t call_id,
                                      std::string_view encoding, std::string_view payload) {
  std::string out(13, '\0');
  out[0] = static_cast<char>(kOpServiceCallResponse);
  PutLittleEndian(service_id, out.data() + 1);
  PutLittleEndian(call_id, out.data() + 5);
  PutLittleEndian(static_cast<std::uint32_t>(encoding.size()), out.data() + 9);
  out.append(encoding);
  out.append(payload);
  return out;
}

}  // namespace wsdf::daemon
