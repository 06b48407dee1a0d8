#include "tools/carmen_drift/odometry_drift.h"

#include <cmath>
#include <numbers>
#include <random>

namespace wsdf {

std::string OdometryDriftOptions::Validate() const {
  if (!(scale_error > -0.5 && scale_error < 0.5)) return "scale error must be in (-0.5, 0.5)";
  if (!std::isfinite(heading_bias_deg_per_m)) return "heading bias must be finite";
  if (!(noise_m_per_m >= 0.0) || !(noise_deg_per_m >= 0.0)) return "noise must be >= 0";
  if (!(drop_probability >= 0.0 && drop_probability < 1.0)) return "drop probability must be in [0, 1)";
  return {};
}

std::vector<std::optional<Pose2D>> DriftOdometry(const std::vector<std::optional<Pose2D>>& odometry,
                                                 const OdometryDriftOptions& options,
                                                 std::vector<bool>* keep) {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<std::optional<Pose2D>> drifted(odometry.size());
  keep->assign(odometry.size(), true);
  std::optional<Pose2D> last_true, last_drifted;
  for (std::size_t i = 0; i < odometry.size(); ++i) {
    // Draw every random number for every scan so that one option does not change the others' sequence.
    const double nx = unit(rng), ny = unit(rng), nyaw = unit(rng), drop = uniform(rng);
    (*keep)[i] = i == 0 || drop >= options.drop_probability;
    if (!odometry[i].has_value()) continue;
    if (!last_true.has_value()) {
      drifted[i] = odometry[i];
    } else {
      const Pose2D delta = last_true->inverse() * *odometry[i];
      const double distance_m = delta.translation().norm();
      const Eigen::Vector2d translation = (1.0 + options.scale_error) * delta.translation() +
                                          options.noise_m_per_m * distance_m * Eigen::Vector2d(nx, ny);
      const double yaw = delta.yaw() + kRadPerDeg * distance_m *
                                           (options.heading_bias_deg_per_m + options.noise_deg_per_m * nyaw);
      drifted[i] = *last_drifted * Pose2D(translation, yaw);
    }
    last_true = odometry[i];
    last_drifted = drifted[i];
  }
  return drifted;
}

}  // namespace wsdf
