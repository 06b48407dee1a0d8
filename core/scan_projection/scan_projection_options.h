#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/scan_projection/deskew_points.h"
#include "core/scan_projection/sensor_mount.h"

namespace wsdf {

/// How a 3D frame becomes a 2D scan.
enum class ProjectionMode {
  kRingSelection,  ///< Only the listed rings (the near-horizontal lasers), every height.
  kHeightBand,     ///< Every ring, only points with z in [z_min_m, z_max_m] in the base frame.
};

/// "ring_selection" or "height_band"; nullopt otherwise.
std::optional<ProjectionMode> ParseProjectionMode(std::string_view name);

/// Options of ScanProjector. Defaults suit an RS-16 mounted level (rings 7 and 8 are its ±1° lasers).
struct ScanProjectionOptions {
  /// Ring selection or height band.
  ProjectionMode mode = ProjectionMode::kHeightBand;
  /// kRingSelection: rings to use (0 = lowest elevation), each < 64.
  std::vector<std::uint16_t> rings{7, 8};
  /// kHeightBand: lowest point height kept, metres in the base frame (above the ground plane).
  double z_min_m = 0.2;
  /// kHeightBand: highest point height kept, metres in the base frame.
  double z_max_m = 2.0;
  /// Angular bins over 360°, starting at -π (bin i is centred on -π + i·2π/beams). 1800 = 0.2°.
  std::size_t beams = 1800;
  /// Points with a horizontal range (from the base origin) below this are dropped, metres.
  double min_range_m = 0.4;
  /// Points at or beyond this horizontal range are dropped; empty bins get this value, metres.
  double max_range_m = 100.0;
  /// Sensor mount (T_base_sensor).
  SensorMount mount;
  /// De-skew of the points when a motion model is given.
  DeskewOptions deskew;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

}  // namespace wsdf
