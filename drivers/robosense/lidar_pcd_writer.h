#pragma once

#include <ostream>
#include <string>

#include "drivers/robosense/lidar_frame.h"

namespace wsdf {

/// Writes `frame` as an ASCII PCD v0.7 cloud (PCL, CloudCompare): fields `x y z intensity ring time`
/// (x, y, z in metres in the sensor frame; intensity 0–255; ring 0 = lowest laser; time = seconds
/// after the frame stamp), WIDTH = point count, HEIGHT 1, unorganised. Floats use the shortest text
/// that reads back to the same float. Returns false if the stream failed.
bool WriteAsciiPcd(const LidarFrame& frame, std::ostream& out);

/// Writes `frame` to the file `path` (overwritten). Returns an error message, empty on success.
std::string WriteAsciiPcdFile(const LidarFrame& frame, const std::string& path);

}  // namespace wsdf
