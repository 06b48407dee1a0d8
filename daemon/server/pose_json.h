#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "daemon/server/pose_message.h"

namespace wsdf::daemon {

/// The protocol's POSE object for `pose` (docs/PROTOCOL.md): class, seq, stamps in ns and s, frame ids,
/// x/y/yaw (m, rad), T_map_odom, covariance (9 numbers, row-major), state, match_score. A field whose
/// value is not finite is left out (never null). Thread-safe.
nlohmann::json PoseToJson(const PoseMessage& pose);

/// One protocol line: `object` serialised compactly with a trailing '\n'. Invalid UTF-8 in strings is
/// replaced, so this never throws.
std::string ToProtocolLine(const nlohmann::json& object);

}  // namespace wsdf::daemon
