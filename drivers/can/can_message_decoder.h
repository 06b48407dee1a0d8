#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/common/sensor_time.h"
#include "core/odometry/imu_measurement.h"
#include "core/odometry/wheel_odometry_measurement.h"
#include "drivers/can/can_frame.h"
#include "drivers/can/can_message_map.h"

namespace wsdf::can {

/// What one frame decoded to: nothing (ignored or rejected; see the stats), an IMU sample or a wheel
/// odometry sample, stamped with the frame's stamp.
using CanMeasurement =
    std::variant<std::monostate, odometry::ImuMeasurement, odometry::WheelOdometryMeasurement>;

/// Counters of CanMessageDecoder.
struct CanDecoderStats {
  std::uint64_t frames = 0;        ///< Frames given to Decode().
  std::uint64_t imu = 0;           ///< IMU measurements produced.
  std::uint64_t wheel = 0;         ///< Wheel measurements produced.
  std::uint64_t unknown_id = 0;    ///< Data frames whose id is not in the map.
  std::uint64_t bad_length = 0;    ///< Mapped frames with a payload length other than the map's.
  std::uint64_t wrong_format = 0;  ///< Mapped frames that are FD when the map says classic, or the reverse.
  std::uint64_t remote = 0;        ///< Remote-request frames, ignored.
  std::uint64_t error_frames = 0;  ///< Error frames, ignored here (see CanBusStatusTracker).
};

/// Reception state of one mapped message.
struct CanMessageStatus {
  std::string name;                      ///< Message name from the map.
  std::uint64_t received = 0;            ///< Frames decoded.
  std::optional<SensorTime> last_stamp;  ///< Stamp of the newest decoded frame.
  bool timed_out = true;                 ///< Nothing for longer than the message's timeout (or never).
};

/// Decodes frames into typed measurements through a CanMessageMap (DBC semantics; values converted to
/// SI units), and tracks per-message timeouts. Not thread-safe.
class CanMessageDecoder {
 public:
  /// `map` must be valid (asserted).
  explicit CanMessageDecoder(CanMessageMap map);

  /// Decodes one frame; monostate for unknown, malformed or non-data frames (counted).
  CanMeasurement Decode(const CanFrame& frame);

  /// Per-message reception state at time `now` (in map order).
  std::vector<CanMessageStatus> Status(SensorTime now) const;

  /// True when any mapped message has timed out at `now`.
  bool AnyTimedOut(SensorTime now) const;

  const CanDecoderStats& stats() const { return stats_; }
  const CanMessageMap& map() const { return map_; }

 private:
  const CanMessageSpec* Accept(const CanFrame& frame);

  CanMessageMap map_;
  std::vector<std::uint64_t> received_;
  std::vector<std::optional<SensorTime>> last_stamp_;
  CanDecoderStats stats_;
};

}  // namespace wsdf::can
