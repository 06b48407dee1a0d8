#pragma once

#include <algorithm>

namespace wsdf {

/// Parameters of the per-update weight, paper eq. (1), and of its use.
struct WsdfWeightOptions {
  /// d_min: ranges at or below this get the full weight W_max, metres.
  double min_distance_m = 5.0;
  /// d_max: ranges at or beyond this get weight 0, metres.
  double max_distance_m = 40.0;
  /// W_max: the weight of one update from a range of d_min or less.
  double max_weight = 1.0;
  /// r%, as a fraction: an update is skipped when its weight is below this fraction of the largest weight
  /// the cell has ever been updated with (so far, blurry observations cannot wash out near, sharp ones).
  double skip_ratio = 0.1;
  /// Cap on the accumulated weight W of a cell, so that the map keeps adapting (eq. (2) would otherwise
  /// freeze a cell once W is large), in units of W_max.
  double max_accumulated_weight = 20.0;
};

/// Eq. (1): w = (1/d² − 1/d_max²) / (1/d_min² − 1/d_max²) · W_max, with d clamped to [d_min, d_max] so that
/// w ∈ [0, W_max].
inline double WsdfUpdateWeight(double range_m, const WsdfWeightOptions& options) {
  const double d = std::clamp(range_m, options.min_distance_m, options.max_distance_m);
  const double inv_max = 1.0 / (options.max_distance_m * options.max_distance_m);
  const double inv_min = 1.0 / (options.min_distance_m * options.min_distance_m);
  return (1.0 / (d * d) - inv_max) / (inv_min - inv_max) * options.max_weight;
}

/// One cell of the weighted signed distance field. `weight == 0` means unknown.
struct WsdfCell {
  float distance_m = 0.0f;         ///< D: weighted mean signed distance to the surface, + on the sensor side.
  float weight = 0.0f;             ///< W: accumulated weight, capped.
  float max_update_weight = 0.0f;  ///< w_last_max: largest single update weight merged so far.

  bool known() const { return weight > 0.0f; }

  /// Merges one observation of signed distance `distance_m` with weight `w` (eq. (2)):
  /// D ← (W·D + w·d)/(W + w), W ← min(W + w, W_cap). Skipped (returns false) when w < r%·w_last_max or w ≤ 0.
  bool Merge(double distance, double w, const WsdfWeightOptions& options) {
    if (!(w > 0.0) || w < options.skip_ratio * static_cast<double>(max_update_weight)) return false;
    const double total = static_cast<double>(weight) + w;
    distance_m = static_cast<float>(
        (static_cast<double>(weight) * static_cast<double>(distance_m) + w * distance) / total);
    weight = static_cast<float>(std::min(total, options.max_accumulated_weight * options.max_weight));
    max_update_weight = std::max(max_update_weight, static_cast<float>(w));
    return true;
  }
};

}  // namespace wsdf
