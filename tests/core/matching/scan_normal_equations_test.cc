#include "core/matching/scan_normal_equations.h"

#include <vector>

#include <Eigen/Cholesky>

#include <gtest/gtest.h>

#include "core/front_end/scan_filter.h"
#include "core/map/wsdf_map.h"
#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

TEST(PointJacobian, MatchesNumericDerivativeOfTheTransform) {
  const Eigen::Vector2d p(1.3, -0.4);
  const Pose2D q(0.2, -1.0, 0.7);
  const Eigen::Matrix<double, 2, 3> J = PointJacobian(p, q.yaw());
  const double h = 1e-7;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step(k) = h;
    const Eigen::Vector2d numeric = (ApplyStep(q, step) * p - q * p) / h;
    EXPECT_NEAR(J(0, k), numeric.x(), 1e-6);
    EXPECT_NEAR(J(1, k), numeric.y(), 1e-6);
  }
}

TEST(ScanNormalEquations, AnalyticGradientMatchesNumericCostGradient) {
  const auto world = testing::SyntheticWorld::Room();
  WsdfMapOptions options;
  options.update_radius_cells = 5;
  WsdfMap map(options);
  const Pose2D truth(1.0, 0.5, 0.3);
  const FilteredScan scan = FilterScan(world.Scan(truth), ScanFilterOptions{});
  std::vector<Eigen::Vector2d> points_map;
  for (const auto& p : scan.points_sensor) points_map.push_back(truth * p);
  map.Integrate(points_map, scan.ranges_m, truth.translation());

  const Pose2D q(1.03, 0.47, 0.31);
  const RobustLoss loss;
  const ScanNormalEquations eq = BuildScanNormalEquations(map, scan.points_sensor, q, loss);
  ASSERT_GT(eq.points_in_map, 100u);
  EXPECT_NEAR(eq.cost, ScanCost(map, scan.points_sensor, q, loss), 1e-12);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step(k) = h;
    const double numeric = (ScanCost(map, scan.points_sensor, ApplyStep(q, step), loss) -
                            ScanCost(map, scan.points_sensor, ApplyStep(q, -step), loss)) /
                           (2 * h);
    // Bilinear interpolation has kinks on cell edges, so allow a small relative slack.
    EXPECT_NEAR(eq.g(k), numeric, 0.02 * std::abs(numeric) + 1e-3) << "parameter " << k;
  }
  // H is JᵀJ: symmetric positive semi-definite.
  EXPECT_TRUE(eq.H.isApprox(eq.H.transpose()));
  EXPECT_GE(eq.H.ldlt().vectorD().minCoeff(), -1e-9);
}

TEST(RobustLoss, WeightsAreDerivativeOverTwoR) {
  for (const auto kind : {RobustLoss::Kind::kNone, RobustLoss::Kind::kHuber, RobustLoss::Kind::kCauchy}) {
    const RobustLoss loss{kind, 0.1};
    for (const double r : {0.01, 0.05, 0.2, 0.7}) {
      const double h = 1e-7;
      const double derivative = (loss.Cost(r + h) - loss.Cost(r - h)) / (2 * h);
      EXPECT_NEAR(loss.Weight(r), derivative / (2 * r), 1e-5) << static_cast<int>(kind) << " r=" << r;
    }
  }
}

}  // namespace
}  // namespace wsdf
