#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2d.h"

namespace wsdf::daemon {

/// The live map's picture as foxglove.Grid wants it: row 0 at the bottom (smallest y), `cells` row-major,
/// one byte per cell, 0 = nothing seen, 1..100 = how often a scan hit the cell (100 = often).
struct LiveMapPicture {
  int width = 0;
  int height = 0;
  double resolution_m = 0.1;
  double origin_x_m = 0.0;  ///< Map position of the lower-left corner of cell (0, 0).
  double origin_y_m = 0.0;
  std::vector<std::uint8_t> cells;
};

/// A cheap picture of the map for watching it grow: the scans' hits counted per cell in the map frame (no
/// ray casting, no probabilities — the saved map is the back-end's business). It covers at most
/// `max_cells` cells per side around the first scan's position; hits outside are ignored. Not thread-safe.
class LiveMap {
 public:
  LiveMap(double resolution_m, int max_cells) : resolution_m_(resolution_m), max_cells_(max_cells) {}

  /// Counts the valid ranges of `scan_base` (a scan in the base frame) seen from `T_map_base`.
  void AddScan(const Pose2D& T_map_base, const LaserScan& scan_base);
  /// Forgets every hit (the map frame was re-anchored).
  void Clear();
  /// True when a hit was added since the last Render().
  bool changed() const { return changed_; }
  /// The picture of every counted cell's bounding box (1 × 1 of nothing when empty).
  LiveMapPicture Render();
  std::size_t occupied_cells() const { return hits_.size(); }

 private:
  static std::uint64_t Key(std::int32_t ix, std::int32_t iy);

  double resolution_m_;
  int max_cells_;
  bool have_centre_ = false;
  std::int64_t centre_ix_ = 0;
  std::int64_t centre_iy_ = 0;
  std::unordered_map<std::uint64_t, std::uint16_t> hits_;
  std::int32_t min_ix_ = 0, max_ix_ = 0, min_iy_ = 0, max_iy_ = 0;
  bool changed_ = false;
};

}  // namespace wsdf::daemon
