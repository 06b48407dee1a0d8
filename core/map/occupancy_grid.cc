#include "core/map/occupancy_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>

namespace wsdf {
namespace {

float LogOdds(double probability) { return static_cast<float>(std::log(probability / (1.0 - probability))); }

// Calls visit(cell) for every cell on the Bresenham line from `from` to `to`, `to` excluded.
template <typename Visitor>
void TraceLine(const Eigen::Vector2i& from, const Eigen::Vector2i& to, Visitor&& visit) {
  const int dx = std::abs(to.x() - from.x()), dy = -std::abs(to.y() - from.y());
  const int sx = from.x() < to.x() ? 1 : -1, sy = from.y() < to.y() ? 1 : -1;
  int error = dx + dy;
  Eigen::Vector2i cell = from;
  while (cell != to) {
    visit(cell);
    const int twice = 2 * error;
    if (twice >= dy) {
      error += dy;
      cell.x() += sx;
    }
    if (twice <= dx) {
      error += dx;
      cell.y() += sy;
    }
  }
}

}  // namespace

std::string OccupancyGridOptions::Validate() const {
  if (!(resolution_m > 0.0)) return "occupancy.resolution_m must be > 0";
  if (!(hit_probability > 0.5 && hit_probability < 1.0))
    return "occupancy.hit_probability must be in (0.5, 1)";
  if (!(miss_probability > 0.0 && miss_probability < 0.5))
    return "occupancy.miss_probability must be in (0, 0.5)";
  if (!(max_log_odds > 0.0)) return "occupancy.max_log_odds must be > 0";
  return {};
}

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& options)
    : options_(options),
      geometry_(options.resolution_m),
      hit_log_odds_(LogOdds(options.hit_probability)),
      miss_log_odds_(LogOdds(options.miss_probability)) {
  assert(options.Validate().empty());
}

void OccupancyGrid::Update(const Eigen::Vector2i& cell, float delta_log_odds) {
  OccupancyCell& c = grid_.At(cell);
  if (c.last_update == update_index_) return;
  c.last_update = update_index_;
  const auto limit = static_cast<float>(options_.max_log_odds);
  c.log_odds = std::clamp(c.log_odds + delta_log_odds, -limit, limit);
}

void OccupancyGrid::Insert(std::span<const Eigen::Vector2d> points_map,
                           const Eigen::Vector2d& sensor_origin_map, std::span<const bool> hits_are_returns) {
  assert(hits_are_returns.empty() || hits_are_returns.size() == points_map.size());
  ++update_index_;
  const Eigen::Vector2i origin = geometry_.CellOf(sensor_origin_map);
  // Hits first, so that a cell both hit and passed through in this scan counts as a hit.
  for (std::size_t i = 0; i < points_map.size(); ++i) {
    if (hits_are_returns.empty() || hits_are_returns[i])
      Update(geometry_.CellOf(points_map[i]), hit_log_odds_);
  }
  for (const Eigen::Vector2d& point : points_map) {
    TraceLine(origin, geometry_.CellOf(point),
              [this](const Eigen::Vector2i& cell) { Update(cell, miss_log_odds_); });
  }
}

double OccupancyGrid::Probability(const Eigen::Vector2i& cell) const {
  const OccupancyCell* c = grid_.Find(cell);
  if (c == nullptr || !c->known()) return 0.5;
  return 1.0 / (1.0 + std::exp(-static_cast<double>(c->log_odds)));
}

double OccupancyGrid::InterpolatedProbability(const Eigen::Vector2d& point_map,
                                              Eigen::Vector2d* gradient) const {
  const Eigen::Vector2d u = geometry_.CenterCoordinates(point_map);
  const Eigen::Vector2d floor_u(std::floor(u.x()), std::floor(u.y()));
  const Eigen::Vector2i base = floor_u.cast<int>();
  const double v00 = Probability(base), v10 = Probability(base + Eigen::Vector2i(1, 0));
  const double v01 = Probability(base + Eigen::Vector2i(0, 1)),
               v11 = Probability(base + Eigen::Vector2i(1, 1));
  const Eigen::Vector2d f = u - floor_u;
  const double inverse_resolution = 1.0 / geometry_.resolution_m();
  gradient->x() = ((1.0 - f.y()) * (v10 - v00) + f.y() * (v11 - v01)) * inverse_resolution;
  gradient->y() = ((1.0 - f.x()) * (v01 - v00) + f.x() * (v11 - v10)) * inverse_resolution;
  return (1.0 - f.y()) * ((1.0 - f.x()) * v00 + f.x() * v10) + f.y() * ((1.0 - f.x()) * v01 + f.x() * v11);
}

bool OccupancyGrid::Evaluate(const Eigen::Vector2d& point_map, double* residual,
                             Eigen::Vector2d* gradient) const {
  Eigen::Vector2d probability_gradient;
  *residual = 1.0 - InterpolatedProbability(point_map, &probability_gradient);
  *gradient = -probability_gradient;
  return true;
}

}  // namespace wsdf
