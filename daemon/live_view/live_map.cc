#include "daemon/live_view/live_map.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace wsdf::daemon {
namespace {

constexpr std::uint16_t kHitsForFull = 5;  // A cell hit this often is drawn at 100.

}  // namespace

std::uint64_t LiveMap::Key(std::int32_t ix, std::int32_t iy) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) | static_cast<std::uint32_t>(iy);
}

void LiveMap::AddScan(const Pose2D& T_map_base, const LaserScan& scan_base) {
  const auto cell_of = [this](double v) { return static_cast<std::int64_t>(std::floor(v / resolution_m_)); };
  if (!have_centre_) {
    have_centre_ = true;
    centre_ix_ = cell_of(T_map_base.x());
    centre_iy_ = cell_of(T_map_base.y());
  }
  const std::int64_t half = max_cells_ / 2;
  for (std::size_t i = 0; i < scan_base.ranges_m.size(); ++i) {
    const double range_m = scan_base.ranges_m[i];
    if (!std::isfinite(range_m) || range_m <= 0.0 || range_m >= scan_base.range_max_m) continue;
    const double angle_rad = scan_base.angle_min_rad + static_cast<double>(i) * scan_base.angle_increment_rad;
    const Eigen::Vector2d p_map =
        T_map_base * Eigen::Vector2d(range_m * std::cos(angle_rad), range_m * std::sin(angle_rad));
    if (!std::isfinite(p_map.x()) || !std::isfinite(p_map.y())) continue;
    const std::int64_t ix = cell_of(p_map.x()), iy = cell_of(p_map.y());
    if (std::abs(ix - centre_ix_) >= half || std::abs(iy - centre_iy_) >= half) continue;
    const auto x32 = static_cast<std::int32_t>(ix), y32 = static_cast<std::int32_t>(iy);
    std::uint16_t& hits = hits_[Key(x32, y32)];
    if (hits == 0) {
      if (hits_.size() == 1) {
        min_ix_ = max_ix_ = x32;
        min_iy_ = max_iy_ = y32;
      }
      min_ix_ = std::min(min_ix_, x32);
      max_ix_ = std::max(max_ix_, x32);
      min_iy_ = std::min(min_iy_, y32);
      max_iy_ = std::max(max_iy_, y32);
    }
    if (hits < kHitsForFull) {
      ++hits;
      changed_ = true;
    }
  }
}

void LiveMap::Clear() {
  hits_.clear();
  have_centre_ = false;
  changed_ = true;
}

LiveMapPicture LiveMap::Render() {
  changed_ = false;
  LiveMapPicture picture;
  picture.resolution_m = resolution_m_;
  if (hits_.empty()) {
    picture.width = picture.height = 1;
    picture.cells.assign(1, 0);
    return picture;
  }
  picture.width = max_ix_ - min_ix_ + 1;
  picture.height = max_iy_ - min_iy_ + 1;
  picture.origin_x_m = min_ix_ * resolution_m_;
  picture.origin_y_m = min_iy_ * resolution_m_;
  picture.cells.assign(static_cast<std::size_t>(picture.width) * static_cast<std::size_t>(picture.height), 0);
  for (const auto& [key, hits] : hits_) {
    const auto ix = static_cast<std::int32_t>(static_cast<std::uint32_t>(key >> 32));
    const auto iy = static_cast<std::int32_t>(static_cast<std::uint32_t>(key & 0xffffffffu));
    const auto row = static_cast<std::size_t>(iy - min_iy_), column = static_cast<std::size_t>(ix - min_ix_);
    picture.cells[row * static_cast<std::size_t>(picture.width) + column] =
        static_cast<std::uint8_t>(100 * hits / kHitsForFull);
  }
  return picture;
}

}  // namespace wsdf::daemon
