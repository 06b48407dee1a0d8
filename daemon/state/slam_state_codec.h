#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/front_end/front_end.h"
#include "core/slam/slam_state.h"

namespace wsdf {

/// The format version this build writes and the only one it reads.
inline constexpr std::uint32_t kSlamStateFormatVersion = 1;
/// The first bytes of every state file.
inline constexpr std::string_view kSlamStateMagic = "WSDFSTAT";

/// Serialises a SlamState to the bytes of a state file:
///
///   "WSDFSTAT" | format version (u32 LE) | payload length (u64 LE) | payload | CRC-32 (u32 LE)
///
/// where the payload is the protobuf message wsdf.state.SlamState (daemon/state/slam_state.proto) and the
/// CRC-32 (zlib's) covers everything before it. Deterministic: the same state gives the same bytes, and
/// decoding then encoding a file gives the file back byte for byte. Every submap's matcher must be the kind
/// of `state.front_end.kind` (else std::bad_cast: a programmer error).
std::string EncodeSlamState(const SlamState& state);

/// Parses the bytes of a state file into `*state`. The loaded map's options are `base` (the configured
/// front-end) with the saved map shape applied (WithMapShape). On failure returns false, leaves `*state`
/// untouched and says why in `*error`, starting with one of: "truncated", "not a wsdf-slam state file",
/// "unsupported format version", "checksum mismatch", "malformed payload", "invalid state".
bool DecodeSlamState(std::string_view bytes, const FrontEndOptions& base, SlamState* state,
                     std::string* error);

/// DecodeSlamState without the framing: the protobuf payload alone (for fuzzing past the checksum).
bool DecodeSlamStatePayload(std::string_view payload, const FrontEndOptions& base, SlamState* state,
                            std::string* error);

}  // namespace wsdf
