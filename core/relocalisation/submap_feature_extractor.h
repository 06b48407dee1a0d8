#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/matching/probability_grid.h"
#include "core/relocalisation/orb_descriptor.h"

namespace wsdf {

struct SubmapFeatureOptions {
  /// Keypoints wanted per map after the quadtree (ORB-SLAM2's nFeatures). 800 rather than 300 since
  /// BENCHMARKS §13.1: more corners of a place are shared by a small query map and a whole submap.
  int max_features = 800;
  /// FAST is run per image cell of this many pixels (ORB-SLAM2's W = 30), with the initial threshold and,
  /// where a cell yields nothing, the minimum one (ORB-SLAM2's iniThFAST / minThFAST).
  int cell_size_px = 30;
  int fast_threshold = 20;
  int min_fast_threshold = 7;
  /// Gaussian blur of the rendered image before detection (sigma in pixels; 0 = none): grid cells are
  /// aliased, and a little smoothing makes corners repeatable between two renderings of the same walls.
  double blur_sigma_px = 1.0;
  /// Render unknown (and uncertain) cells as free space: the image shows the walls only, so that a corner
  /// looks the same in a small query map (mostly unexplored) as in a full submap (explored around it).
  bool unknown_as_free = true;

  std::string Validate() const;
  /// Names everything that shapes the features (these options and the OpenCV version, whose ORB computes
  /// the descriptors): features saved with one id are reused only under the same id.
  std::string Id() const;
};

/// Counters of one extraction.
struct SubmapFeatureDiagnostics {
  int image_width_px = 0;
  int image_height_px = 0;
  std::size_t fast_keypoints = 0;  ///< Before the quadtree.
  std::size_t kept_keypoints = 0;  ///< After it (with a descriptor).
};

/// Keypoints of one map with their ORB descriptors; positions in metres in the map's (grid) frame.
struct SubmapFeatures {
  std::vector<Eigen::Vector2d> keypoints_m;
  std::vector<OrbDescriptor> descriptors;
  SubmapFeatureDiagnostics diagnostics;
};

/// The picture of a probability grid that features are detected on: one pixel per cell, row = y cell,
/// column = x cell, padded by `pad_px` on every side; three levels: walls (p ≥ 0.6) black, free (p ≤ 0.4)
/// white, unknown and uncertain cells grey (128).
struct GridImage {
  int width_px = 0;
  int height_px = 0;
  int pad_px = 0;
  std::vector<std::uint8_t> pixels;  // row-major
};
/// `unknown_as_free`: unknown and uncertain cells white too (two levels).
GridImage RenderGridImage(const ProbabilityGrid& grid, int pad_px, bool unknown_as_free = false);

/// Renders a submap's probability grid to an 8-bit image, detects FAST corners per image cell (ORB-SLAM2's
/// grid of cells with a fallback threshold), spreads them with a quadtree keeping the strongest per node,
/// orients them by the intensity centroid and computes 32-byte ORB descriptors with OpenCV (one scale: every
/// map has the same resolution). Pure computation; const and thread-safe.
class SubmapFeatureExtractor {
 public:
  explicit SubmapFeatureExtractor(const SubmapFeatureOptions& options);

  SubmapFeatures Extract(const ProbabilityGrid& grid) const;
  const SubmapFeatureOptions& options() const { return options_; }

 private:
  SubmapFeatureOptions options_;
};

}  // namespace wsdf
