#include "core/map/deming_line_fit.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

std::vector<Eigen::Vector2d> NoisyLine(double angle_rad, const Eigen::Vector2d& through, double noise_m,
                                       int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  const Eigen::Vector2d dir(std::cos(angle_rad), std::sin(angle_rad));
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < n; ++i) {
    const double s = -1.0 + 2.0 * i / (n - 1);
    points.push_back(through + s * dir + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  return points;
}

double AngleBetweenLines(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

class DemingLineFitAtAngle : public ::testing::TestWithParam<double> {};

TEST_P(DemingLineFitAtAngle, RecoversNoisyLine) {
  const double angle = GetParam();
  const Eigen::Vector2d through(1.5, -0.7);
  const auto points = NoisyLine(angle, through, 0.01, 200, 7);
  const std::optional<Line2D> line = FitDemingLine(points);
  ASSERT_TRUE(line.has_value());
  EXPECT_LT(AngleBetweenLines(line->direction, Eigen::Vector2d(std::cos(angle), std::sin(angle))), 0.01);
  EXPECT_LT(std::abs(line->SignedDistance(through)), 0.005);
  EXPECT_NEAR(line->rms_residual_m, 0.01, 0.003);  // orthogonal noise σ = 0.01
  EXPECT_NEAR(line->direction.norm(), 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllOrientations, DemingLineFitAtAngle,
                         ::testing::Values(0.0, 0.3, std::numbers::pi / 4, 1.2, std::numbers::pi / 2, 2.0,
                                           3.0, -std::numbers::pi / 2));

TEST(DemingLineFit, ExactVerticalAndHorizontalLines) {
  const std::vector<Eigen::Vector2d> vertical = {{2, 0}, {2, 1}, {2, 3}};
  const auto v = FitDemingLine(vertical);
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(std::abs(v->direction.y()), 1.0, 1e-12);
  EXPECT_NEAR(v->rms_residual_m, 0.0, 1e-12);
  const std::vector<Eigen::Vector2d> horizontal = {{0, 1}, {1, 1}, {5, 1}};
  const auto h = FitDemingLine(horizontal);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(std::abs(h->direction.x()), 1.0, 1e-12);
}

TEST(DemingLineFit, MatchesClosedFormSlopeWithVarianceRatio) {
  // With δ ≠ 1 the fit is the classical Deming estimator; check the slope against the textbook formula.
  const std::vector<Eigen::Vector2d> points = {{0, 0.1}, {1, 0.9}, {2, 2.2}, {3, 2.8}, {4, 4.1}};
  const double delta = 2.5;
  double mx = 0, my = 0;
  for (const auto& p : points) mx += p.x(), my += p.y();
  mx /= 5, my /= 5;
  double sxx = 0, syy = 0, sxy = 0;
  for (const auto& p : points) {
    sxx += (p.x() - mx) * (p.x() - mx);
    syy += (p.y() - my) * (p.y() - my);
    sxy += (p.x() - mx) * (p.y() - my);
  }
  const double beta =
      (syy - delta * sxx + std::sqrt((syy - delta * sxx) * (syy - delta * sxx) + 4 * delta * sxy * sxy)) /
      (2 * sxy);
  const auto line = FitDemingLine(points, delta);
  ASSERT_TRUE(line.has_value());
  EXPECT_NEAR(line->direction.y() / line->direction.x(), beta, 1e-9);
  EXPECT_NEAR(line->point_m.x(), mx, 1e-12);
  EXPECT_NEAR(line->point_m.y(), my, 1e-12);
}

TEST(DemingLineFit, RejectsDegenerateInput) {
  EXPECT_FALSE(FitDemingLine(std::vector<Eigen::Vector2d>{}).has_value());
  EXPECT_FALSE(FitDemingLine(std::vector<Eigen::Vector2d>{{1, 1}}).has_value());
  EXPECT_FALSE(FitDemingLine(std::vector<Eigen::Vector2d>{{1, 1}, {1, 1}, {1, 1}}).has_value());
}

}  // namespace
}  // namespace wsdf
