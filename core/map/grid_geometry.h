#pragma once

#include <cmath>

#include <Eigen/Core>

namespace wsdf {

/// Maps between metric map coordinates and integer cell indices of a grid with square cells of
/// `resolution_m`. Cell (i, j) covers [i·r, (i+1)·r) × [j·r, (j+1)·r); its centre is at ((i+½)·r, (j+½)·r).
class GridGeometry {
 public:
  explicit GridGeometry(double resolution_m)
      : resolution_m_(resolution_m), inverse_resolution_(1.0 / resolution_m) {}

  double resolution_m() const { return resolution_m_; }

  Eigen::Vector2i CellOf(const Eigen::Vector2d& point_m) const {
    return Eigen::Vector2i(static_cast<int>(std::floor(point_m.x() * inverse_resolution_)),
                           static_cast<int>(std::floor(point_m.y() * inverse_resolution_)));
  }
  Eigen::Vector2d CenterOf(const Eigen::Vector2i& cell) const {
    return (cell.cast<double>() + Eigen::Vector2d::Constant(0.5)) * resolution_m_;
  }
  /// Continuous cell coordinates in which cell centres fall on integers (for bilinear interpolation).
  Eigen::Vector2d CenterCoordinates(const Eigen::Vector2d& point_m) const {
    return point_m * inverse_resolution_ - Eigen::Vector2d::Constant(0.5);
  }

 private:
  double resolution_m_;
  double inverse_resolution_;
};

}  // namespace wsdf
