#pragma once

#include <optional>
#include <string>

namespace wsdf::synth {

/// What a synthesised laser beam hits.
enum class Surface { kNone, kWall, kFloor, kCeiling };

/// One synthesised return: the distance the LiDAR reports along the beam (metres, before the decoder adds
/// the lens offset) and what it hit.
struct RingReturn {
  double distance_m = 0.0;
  Surface surface = Surface::kNone;
};

/// Options of RingReturnModel.
struct RingReturnModelOptions {
  /// Height of the LiDAR's optical centre above the floor, metres.
  double mount_height_m = 0.5;
  /// Height of the ceiling above the floor, metres.
  double ceiling_height_m = 3.0;
  /// Lens-centre offset Rx of the model (the decoder adds it to the horizontal range), metres.
  double lens_offset_m = 0.0;

  /// Empty when valid, otherwise what is wrong.
  std::string Validate() const;
};

/// The synthetic world of a recording: a flat floor, a flat ceiling, and vertical walls where the 2D scan
/// saw them. A beam at elevation ω along an azimuth whose 2D range is r (nullopt: no wall seen) returns:
/// scan lasers (the near-horizontal ones carrying the 2D scan): the wall at horizontal range r, or nothing;
/// downward lasers: the wall if it is nearer than the floor hit (horizontal mount_height / tan|ω|), else the
/// floor; upward lasers: the wall or the ceiling likewise. Distances are chosen so that the decoded point's
/// horizontal range (d·cosω + Rx) is exactly the target. Pure; thread-safe.
class RingReturnModel {
 public:
  /// `options` must be valid (asserted).
  explicit RingReturnModel(const RingReturnModelOptions& options);

  RingReturn Return(double elevation_deg, bool scan_laser, std::optional<double> wall_range_m) const;

 private:
  RingReturn Along(double horizontal_m, double elevation_rad, Surface surface) const;

  RingReturnModelOptions options_;
};

}  // namespace wsdf::synth
