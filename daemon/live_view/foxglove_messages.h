#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"
#include "daemon/live_view/live_map.h"
#include "daemon/server/pose_message.h"

namespace wsdf::daemon {

/// The live view's messages as JSON text in the standard Foxglove schemas (@foxglove/schemas; the same
/// schemas are advertised, see foxglove_schemas.h). Times are {sec, nsec}; a negative stamp is sent as 0.
/// Planar poses become 3D ones with z = 0 and a rotation about z.

/// foxglove.PoseInFrame: T_map_base of `pose` in its frame_id.
std::string PoseInFrameJson(const PoseMessage& pose);
/// foxglove.FrameTransform: T_parent_child.
std::string FrameTransformJson(std::int64_t stamp_ns, std::string_view parent_frame_id,
                               std::string_view child_frame_id, const Pose2D& T_parent_child);
/// foxglove.LaserScan in `frame_id` (the base frame): ranges rounded to mm; a range that is not a hit
/// (NaN, infinite, <= 0, >= range_max_m) is sent as 0.
std::string LaserScanJson(std::int64_t stamp_ns, std::string_view frame_id, const LaserScan& scan);
/// foxglove.Grid: one UINT8 field "occupancy", the cells base64-encoded as the schema declares.
std::string GridJson(std::int64_t stamp_ns, std::string_view frame_id, const LiveMapPicture& picture);
/// foxglove.PosesInFrame: the trajectory.
std::string PosesInFrameJson(std::int64_t stamp_ns, std::string_view frame_id, std::span<const Pose2D> poses);
/// Standard base64 (RFC 4648, with padding).
std::string Base64Encode(std::span<const std::uint8_t> bytes);

}  // namespace wsdf::daemon
