#include "core/relocalisation/wall_direction_histogram.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/relocalisation/submap_feature_extractor.h"

namespace wsdf {
namespace {

constexpr double kMinSeparationRad = 10.0 * std::numbers::pi / 180.0;

}  // namespace

WallDirectionHistogram WallDirectionHistogram::FromGrid(const ProbabilityGrid& grid) {
  WallDirectionHistogram histogram;
  GridImage rendered = RenderGridImage(grid, /*pad_px=*/2, /*unknown_as_free=*/true);
  if (rendered.width_px < 3 || rendered.height_px < 3) return histogram;
  cv::Mat image(rendered.height_px, rendered.width_px, CV_8UC1, rendered.pixels.data());
  cv::Mat smooth, dx, dy;
  cv::GaussianBlur(image, smooth, cv::Size(0, 0), 2.0);  // less aliasing of slanted walls
  cv::Sobel(smooth, dx, CV_32F, 1, 0, 3);
  cv::Sobel(smooth, dy, CV_32F, 0, 1, 3);
  std::vector<double> raw(kBins, 0.0);
  for (int row = 0; row < dx.rows; ++row) {
    const float* gx = dx.ptr<float>(row);
    const float* gy = dy.ptr<float>(row);
    for (int col = 0; col < dx.cols; ++col) {
      const double magnitude = std::hypot(gx[col], gy[col]);
      if (magnitude < 1.0) continue;
      // Rows are y cells and columns x cells: the image's angle is the grid frame's.
      double angle = std::atan2(static_cast<double>(gy[col]), static_cast<double>(gx[col]));
      angle = std::fmod(angle + 2.0 * std::numbers::pi, std::numbers::pi);
      const int bin = std::min(kBins - 1, static_cast<int>(angle / std::numbers::pi * kBins));
      raw[static_cast<std::size_t>(bin)] += magnitude;
      histogram.total_weight_ += magnitude;
    }
  }
  for (int b = 0; b < kBins; ++b) {  // [1 2 1] / 4, circular
    const auto at = [&raw](int i) { return raw[static_cast<std::size_t>((i + kBins) % kBins)]; };
    histogram.bins_[static_cast<std::size_t>(b)] = 0.25 * at(b - 1) + 0.5 * at(b) + 0.25 * at(b + 1);
  }
  return histogram;
}

std::vector<double> WallDirectionHistogram::RotationsOnto(const WallDirectionHistogram& target,
                                                          int count) const {
  std::vector<double> rotations;
  if (total_weight_ <= 0.0 || target.total_weight_ <= 0.0 || count < 1) return rotations;
  // c[k]: this map turned by k bins against the target.
  std::vector<double> correlation(kBins, 0.0);
  for (int k = 0; k < kBins; ++k)
    for (int i = 0; i < kBins; ++i)
      correlation[static_cast<std::size_t>(k)] +=
          bins_[static_cast<std::size_t>(i)] * target.bins_[static_cast<std::size_t>((i + k) % kBins)];
  std::vector<int> order(kBins);
  for (int k = 0; k < kBins; ++k) order[static_cast<std::size_t>(k)] = k;
  std::sort(order.begin(), order.end(), [&correlation](int a, int b) {
    return correlation[static_cast<std::size_t>(a)] > correlation[static_cast<std::size_t>(b)] ||
           (correlation[static_cast<std::size_t>(a)] == correlation[static_cast<std::size_t>(b)] && a < b);
  });
  const double bin_rad = std::numbers::pi / kBins;
  for (const int k : order) {
    const auto c = [&correlation](int i) {
      return correlation[static_cast<std::size_t>((i + kBins) % kBins)];
    };
    if (c(k) < c(k - 1) || c(k) < c(k + 1)) continue;  // not a local maximum
    const double rotation = k * bin_rad;
    const bool near = std::any_of(rotations.begin(), rotations.end(), [rotation](double other) {
      const double d = std::abs(rotation - other);
      return std::min(d, std::numbers::pi - d) < kMinSeparationRad;
    });
    if (near) continue;
    rotations.push_back(rotation);
    if (static_cast<int>(rotations.size()) == count) break;
  }
  return rotations;
}

}  // namespace wsdf
