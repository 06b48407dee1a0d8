// Fuzzes the parsers of client input in the Foxglove WebSocket server: a binary client message (service call
// request) and a subprotocol offer. Neither may crash, read out of bounds, or accept an inconsistent frame.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>

#include "daemon/live_view/foxglove_wire.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  std::string error;
  if (const auto request = wsdf::daemon::ParseServiceCallRequest(bytes, &error)) {
    if (13 + request->encoding.size() + request->payload.size() != size) std::abort();
    // Re-encoding gives the same bytes (after the opcode).
    const std::string again = wsdf::daemon::EncodeServiceCallResponse(request->service_id, request->call_id,
                                                                      request->encoding, request->payload);
    if (again.size() != size ||
        again.compare(1, std::string::npos, reinterpret_cast<const char*>(data) + 1, size - 1) != 0) {
      std::abort();
    }
  } else if (error.empty()) {
    std::abort();
  }
  const std::string_view offer(reinterpret_cast<const char*>(data), size);
  if (const auto chosen = wsdf::daemon::ChooseFoxgloveSubprotocol(offer)) {
    if (*chosen != wsdf::daemon::kFoxgloveSubprotocolV1 &&
        *chosen != wsdf::daemon::kFoxgloveSubprotocolSdkV1) {
      std::abort();
    }
  }
  return 0;
}
