#pragma once

#include <cstdint>
#include <vector>

#include "core/common/sensor_time.h"
#include "drivers/robosense/lidar_point.h"

namespace wsdf {

/// One assembled LiDAR rotation (or the partial one at the start or end of a stream).
/// `stamp` is the firing time of the frame's **first** point slot (the first block of the frame,
/// record 0, whether or not that record was a valid return); every point's `time_offset_s` is
/// relative to it and is non-negative. Points are in packet order: block by block, record by record.
/// Value type.
struct LidarFrame {
  SensorTime stamp{};              ///< Time of the first block's first firing.
  std::uint64_t sequence = 0;      ///< 0, 1, 2, ... in the order frames were emitted.
  std::vector<LidarPoint> points;  ///< Sensor frame, metres.
  std::uint32_t packet_count = 0;  ///< MSOP packets that contributed blocks.
  std::uint32_t packet_gaps = 0;   ///< Azimuth jumps inside the frame (lost packets).
  float temperature_c = 0.0f;      ///< Sensor temperature from the last packet, °C.
  bool starts_at_split = false;    ///< False for the first frame of a stream (begun mid-turn).
};

}  // namespace wsdf
