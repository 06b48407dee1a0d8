#pragma once

#include <span>
#include <vector>

#include "core/matching/probability_grid.h"

namespace wsdf {

/// How often each direction of wall occurs in a map: the gradient directions of its walls-only rendering
/// (RenderGridImage with unknown cells as free, smoothed, Sobel), modulo 180° (a wall has no sign), weighted
/// by the gradient's magnitude, in `bins` bins, circularly smoothed. Two maps of the same place differ by the
/// rotation between their frames, which the circular cross-correlation of their histograms recovers modulo
/// 180° — the rotation prior of a whole-map search when image features find nothing (Röfer's histogram
/// matching). Value type; pure computation.
class WallDirectionHistogram {
 public:
  static constexpr int kBins = 90;  // 2° each

  static WallDirectionHistogram FromGrid(const ProbabilityGrid& grid);

  /// The `count` rotations (radians, in [0, π)) that best turn this map's walls onto `target`'s: the highest
  /// local maxima of the cross-correlation, at least 10° apart; the same rotation + π fits as well (the
  /// caller tries both). Empty when either map has no wall.
  std::vector<double> RotationsOnto(const WallDirectionHistogram& target, int count) const;

  std::span<const double> bins() const { return bins_; }
  double total_weight() const { return total_weight_; }

 private:
  std::vector<double> bins_ = std::vector<double>(kBins, 0.0);
  double total_weight_ = 0.0;
};

}  // namespace wsdf
