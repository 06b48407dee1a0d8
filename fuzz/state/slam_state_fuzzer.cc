// Fuzzes the state-file loader (DecodeSlamState, as --load-state and the daemon read a saved map). The first
// byte picks the framed file (even) or the bare protobuf payload (odd: past the checksum, which random bytes
// almost never pass). Any bytes give a state or an error, never a crash; a state that loads saves to bytes
// that load again and save to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "daemon/state/slam_state_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  wsdf::SlamState state;
  std::string error;
  const bool loaded = (data[0] & 1u) == 0 ? wsdf::DecodeSlamState(bytes, {}, &state, &error)
                                          : wsdf::DecodeSlamStatePayload(bytes, {}, &state, &error);
  if (!loaded) {
    if (error.empty()) std::abort();
    return 0;
  }
  const std::string saved = wsdf::EncodeSlamState(state);
  wsdf::SlamState reloaded;
  if (!wsdf::DecodeSlamState(saved, {}, &reloaded, &error)) std::abort();
  if (wsdf::EncodeSlamState(reloaded) != saved) std::abort();
  return 0;
}
