#include "core/relocalisation/submap_feature_extractor.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/relocalisation/keypoint_quadtree.h"

namespace wsdf {
namespace {

constexpr int kPatchSize = 31;  // ORB's patch; also its edge threshold
constexpr int kHalfPatch = kPatchSize / 2;
constexpr int kPadPx = kPatchSize + 1;
constexpr std::uint8_t kWallValue = 153;  // p >= 0.6
constexpr std::uint8_t kFreeValue = 102;  // p <= 0.4

// The intensity-centroid orientation of ORB (Rublee et al. 2011) over a disc of radius kHalfPatch, degrees.
float IntensityCentroidAngleDeg(const cv::Mat& image, const cv::Point2f& pt) {
  const int cx = cvRound(pt.x), cy = cvRound(pt.y);
  double m01 = 0.0, m10 = 0.0;
  for (int dy = -kHalfPatch; dy <= kHalfPatch; ++dy) {
    const int dx_max = static_cast<int>(std::sqrt(static_cast<double>(kHalfPatch * kHalfPatch - dy * dy)));
    const std::uint8_t* row = image.ptr<std::uint8_t>(cy + dy);
    for (int dx = -dx_max; dx <= dx_max; ++dx) {
      const double value = row[cx + dx];
      m10 += dx * value;
      m01 += dy * value;
    }
  }
  double angle = std::atan2(m01, m10) * 180.0 / std::numbers::pi;
  if (angle < 0.0) angle += 360.0;
  return static_cast<float>(angle);
}

std::vector<cv::KeyPoint> DetectPerCell(const cv::Mat& image, const SubmapFeatureOptions& options) {
  std::vector<cv::KeyPoint> all;
  const int min_xy = kPadPx - 3, max_x = image.cols - kPadPx + 3, max_y = image.rows - kPadPx + 3;
  const int cell = options.cell_size_px;
  for (int y0 = min_xy; y0 < max_y; y0 += cell) {
    for (int x0 = min_xy; x0 < max_x; x0 += cell) {
      // Cells overlap by 3 pixels each side so that FAST's circle sees the whole cell.
      const int x1 = std::min(x0 + cell + 6, max_x), y1 = std::min(y0 + cell + 6, max_y);
      if (x1 - x0 < 7 || y1 - y0 < 7) continue;
      const cv::Mat roi = image(cv::Range(y0, y1), cv::Range(x0, x1));
      std::vector<cv::KeyPoint> found;
      cv::FAST(roi, found, options.fast_threshold, true);
      if (found.empty()) cv::FAST(roi, found, options.min_fast_threshold, true);
      for (cv::KeyPoint& kp : found) {
        kp.pt.x += static_cast<float>(x0);
        kp.pt.y += static_cast<float>(y0);
        all.push_back(kp);
      }
    }
  }
  return all;
}

}  // namespace

std::string SubmapFeatureOptions::Validate() const {
  if (max_features < 1) return "max_features must be >= 1";
  if (cell_size_px < 8) return "cell_size_px must be >= 8";
  if (fast_threshold < 1 || min_fast_threshold < 1 || min_fast_threshold > fast_threshold)
    return "FAST thresholds must satisfy 1 <= min_fast_threshold <= fast_threshold";
  if (!(blur_sigma_px >= 0.0) || blur_sigma_px > 10.0) return "blur_sigma_px must be in [0, 10]";
  return {};
}

std::string SubmapFeatureOptions::Id() const {
  char text[192];
  std::snprintf(text, sizeof(text),
                "orb-v1 opencv-%s max_features=%d cell_size_px=%d fast_threshold=%d/%d blur_sigma_px=%.17g "
                "unknown_as_free=%d",
                CV_VERSION, max_features, cell_size_px, fast_threshold, min_fast_threshold, blur_sigma_px,
                unknown_as_free ? 1 : 0);
  return text;
}

GridImage RenderGridImage(const ProbabilityGrid& grid, int pad_px, bool unknown_as_free) {
  const std::uint8_t unknown = unknown_as_free ? 255 : 128;
  GridImage image;
  image.pad_px = pad_px;
  image.width_px = grid.size_cells().x() + 2 * pad_px;
  image.height_px = grid.size_cells().y() + 2 * pad_px;
  image.pixels.assign(static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px),
                      unknown);
  for (int y = 0; y < grid.size_cells().y(); ++y) {
    for (int x = 0; x < grid.size_cells().x(); ++x) {
      const std::uint8_t value = grid.Value(grid.origin_cell() + Eigen::Vector2i(x, y));
      if (value == 0) continue;  // unknown
      const auto index = static_cast<std::size_t>(y + pad_px) * static_cast<std::size_t>(image.width_px) +
                         static_cast<std::size_t>(x + pad_px);
      // Three levels: walls black, free white, uncertain grey, so that only the map's structure makes
      // corners (the free space's probability noise would make spurious ones).
      image.pixels[index] = value >= kWallValue ? 0 : (value <= kFreeValue ? 255 : unknown);
    }
  }
  return image;
}

SubmapFeatureExtractor::SubmapFeatureExtractor(const SubmapFeatureOptions& options) : options_(options) {
  assert(options_.Validate().empty());
}

SubmapFeatures SubmapFeatureExtractor::Extract(const ProbabilityGrid& grid) const {
  SubmapFeatures features;
  if (grid.empty()) return features;
  GridImage rendered = RenderGridImage(grid, kPadPx, options_.unknown_as_free);
  features.diagnostics.image_width_px = rendered.width_px;
  features.diagnostics.image_height_px = rendered.height_px;
  cv::Mat image(rendered.height_px, rendered.width_px, CV_8UC1, rendered.pixels.data());
  if (options_.blur_sigma_px > 0.0) cv::GaussianBlur(image, image, cv::Size(0, 0), options_.blur_sigma_px);

  const std::vector<cv::KeyPoint> detected = DetectPerCell(image, options_);
  features.diagnostics.fast_keypoints = detected.size();
  const cv::Rect2f bounds(static_cast<float>(kPadPx), static_cast<float>(kPadPx),
                          static_cast<float>(grid.size_cells().x()),
                          static_cast<float>(grid.size_cells().y()));
  std::vector<cv::KeyPoint> kept =
      DistributeQuadtree(detected, bounds, static_cast<std::size_t>(options_.max_features));
  for (cv::KeyPoint& kp : kept) {
    kp.size = static_cast<float>(kPatchSize);
    kp.octave = 0;
    kp.angle = IntensityCentroidAngleDeg(image, kp.pt);
  }
  cv::Ptr<cv::ORB> orb = cv::ORB::create(options_.max_features, 1.2f, 1, kHalfPatch, 0, 2,
                                         cv::ORB::HARRIS_SCORE, kPatchSize, options_.fast_threshold);
  cv::Mat descriptors;
  orb->compute(image, kept, descriptors);  // drops keypoints too close to the border (none, given the pad)
  const double resolution_m = grid.resolution_m();
  for (int i = 0; i < descriptors.rows; ++i) {
    const cv::KeyPoint& kp = kept[static_cast<std::size_t>(i)];
    const Eigen::Vector2d cell(static_cast<double>(kp.pt.x) - kPadPx + grid.origin_cell().x() + 0.5,
                               static_cast<double>(kp.pt.y) - kPadPx + grid.origin_cell().y() + 0.5);
    features.keypoints_m.push_back(cell * resolution_m);
    OrbDescriptor d;
    std::copy_n(descriptors.ptr<std::uint8_t>(i), d.size(), d.begin());
    features.descriptors.push_back(d);
  }
  features.diagnostics.kept_keypoints = features.descriptors.size();
  return features;
}

}  // namespace wsdf
