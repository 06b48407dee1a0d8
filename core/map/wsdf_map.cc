#include "core/map/wsdf_map.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/map/deming_line_fit.h"

namespace wsdf {
namespace {

std::int64_t CellKey(const Eigen::Vector2i& cell) {
  return static_cast<std::int64_t>((static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell.x())) << 32) |
                                   static_cast<std::uint32_t>(cell.y()));
}

// The surface near one hit cell, and the weight its updates carry.
struct SurfaceLine {
  Line2D line;
  double weight = 0.0;
};

std::vector<Eigen::Vector2i> OffsetsWithinRadius(int radius_cells) {
  std::vector<Eigen::Vector2i> offsets;
  for (int dy = -radius_cells; dy <= radius_cells; ++dy) {
    for (int dx = -radius_cells; dx <= radius_cells; ++dx) {
      if (dx * dx + dy * dy <= radius_cells * radius_cells) offsets.emplace_back(dx, dy);
    }
  }
  return offsets;
}

}  // namespace

std::string WsdfMapOptions::Validate() const {
  if (!(resolution_m > 0.0)) return "wsdf.resolution_m must be > 0";
  if (update_radius_cells < 1 || update_radius_cells > 20)
    return "wsdf.update_radius_cells must be in [1, 20]";
  if (min_points_per_fit < 2) return "wsdf.min_points_per_fit must be >= 2";
  if (!(deming_error_variance_ratio > 0.0)) return "wsdf.deming_error_variance_ratio must be > 0";
  if (!(weight.min_distance_m > 0.0)) return "wsdf.weight.min_distance_m must be > 0";
  if (!(weight.max_distance_m > weight.min_distance_m))
    return "wsdf.weight.max_distance_m must be > min_distance_m";
  if (!(weight.max_weight > 0.0)) return "wsdf.weight.max_weight must be > 0";
  if (!(weight.skip_ratio >= 0.0 && weight.skip_ratio <= 1.0))
    return "wsdf.weight.skip_ratio must be in [0, 1]";
  if (!(weight.max_accumulated_weight >= 1.0)) return "wsdf.weight.max_accumulated_weight must be >= 1";
  return {};
}

WsdfMap::WsdfMap(const WsdfMapOptions& options)
    : options_(options),
      geometry_(options.resolution_m),
      truncation_m_((options.update_radius_cells + 1) * options.resolution_m),
      update_offsets_(OffsetsWithinRadius(options.update_radius_cells)) {
  assert(options.Validate().empty());
}

WsdfIntegrationStats WsdfMap::Integrate(std::span<const Eigen::Vector2d> points_map,
                                        std::span<const double> ranges_m,
                                        const Eigen::Vector2d& sensor_origin_map) {
  assert(points_map.size() == ranges_m.size());
  WsdfIntegrationStats stats;
  // 1. Group the points by cell.
  std::vector<std::pair<std::int64_t, std::size_t>> keyed(points_map.size());
  for (std::size_t i = 0; i < points_map.size(); ++i)
    keyed[i] = {CellKey(geometry_.CellOf(points_map[i])), i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<HitCell>& hits = scratch_hits_;
  hits.clear();
  CellHashTable<std::size_t>& hit_of_cell = scratch_hit_of_cell_;
  hit_of_cell.Reset(points_map.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      hits.push_back({geometry_.CellOf(points_map[keyed[i].second]), i, i});
      hit_of_cell.TryEmplace(hits.back().cell, hits.size() - 1);
    }
    hits.back().end = i + 1;
  }
  stats.hit_cells = hits.size();

  // 2. Fit the surface line of each hit cell (its own points, else its neighbourhood's; Deming regression).
  std::vector<SurfaceLine> lines(hits.size());
  std::vector<Eigen::Vector2d> fit_points;
  for (std::size_t h = 0; h < hits.size(); ++h) {
    fit_points.clear();
    double range_sum_m = 0.0;
    for (std::size_t i = hits[h].begin; i < hits[h].end; ++i) {
      fit_points.push_back(points_map[keyed[i].second]);
      range_sum_m += ranges_m[keyed[i].second];
    }
    const std::size_t own_points = fit_points.size();
    const Eigen::Vector2d own_centroid = [&] {
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      for (std::size_t i = 0; i < own_points; ++i) c += fit_points[i];
      return Eigen::Vector2d(c / static_cast<double>(own_points));
    }();
    if (static_cast<int>(own_points) < options_.min_points_per_fit) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const std::size_t* neighbour = hit_of_cell.Find(hits[h].cell + Eigen::Vector2i(dx, dy));
          if (neighbour == nullptr) continue;
          for (std::size_t i = hits[*neighbour].begin; i < hits[*neighbour].end; ++i) {
            fit_points.push_back(points_map[keyed[i].second]);
          }
        }
      }
    }
    std::optional<Line2D> line = FitDemingLine(fit_points, options_.deming_error_variance_ratio);
    if (line.has_value()) {
      ++(static_cast<int>(own_points) >= options_.min_points_per_fit ? stats.own_fits
                                                                     : stats.neighbourhood_fits);
      line->point_m = line->point_m + line->direction * line->direction.dot(own_centroid - line->point_m);
    } else {
      ++stats.beam_normal_lines;
      const Eigen::Vector2d beam = (own_centroid - sensor_origin_map).normalized();
      line = Line2D{own_centroid, Eigen::Vector2d(-beam.y(), beam.x()), 0.0};
    }
    if (line->normal().dot(sensor_origin_map - line->point_m) < 0.0) line->direction = -line->direction;
    lines[h] = {*line, WsdfUpdateWeight(range_sum_m / static_cast<double>(own_points), options_.weight)};
  }

  // 3. Every cell within K of a hit takes the line of its nearest hit cell.
  CellHashTable<UpdateCandidate>& candidates = scratch_candidates_;
  candidates.Reset(hits.size() * update_offsets_.size());
  for (std::size_t h = 0; h < hits.size(); ++h) {
    for (const Eigen::Vector2i& offset : update_offsets_) {
      const int squared = offset.squaredNorm();
      auto [candidate, inserted] = candidates.TryEmplace(hits[h].cell + offset, UpdateCandidate{squared, h});
      if (!inserted && squared < candidate->squared_offset_cells) *candidate = {squared, h};
    }
  }

  // 4. Merge the signed distances (eq. (2), with the r% rule).
  candidates.ForEach([&](const Eigen::Vector2i& cell, const UpdateCandidate& candidate) {
    const SurfaceLine& surface = lines[candidate.line_index];
    if (!(surface.weight > 0.0)) {  // beyond d_max: nothing to merge, and no tile to allocate
      ++stats.updates_skipped;
      return;
    }
    const double distance_m =
        std::clamp(surface.line.SignedDistance(geometry_.CenterOf(cell)), -truncation_m_, truncation_m_);
    if (grid_.At(cell).Merge(distance_m, surface.weight, options_.weight)) {
      ++stats.cells_updated;
    } else {
      ++stats.updates_skipped;
    }
  });
  return stats;
}

std::optional<WsdfSample> WsdfMap::Sample(const Eigen::Vector2d& point_map) const {
  const Eigen::Vector2d u = geometry_.CenterCoordinates(point_map);
  const Eigen::Vector2d floor_u(std::floor(u.x()), std::floor(u.y()));
  const Eigen::Vector2i base = floor_u.cast<int>();
  std::array<const WsdfCell*, 4> block;
  grid_.FindBlock2x2(base, &block);
  const auto [c00, c10, c01, c11] = block;
  if (c00 == nullptr || c10 == nullptr || c01 == nullptr || c11 == nullptr) return std::nullopt;
  if (!c00->known() || !c10->known() || !c01->known() || !c11->known()) return std::nullopt;
  const Eigen::Vector2d f = u - floor_u;
  const double v00 = c00->distance_m, v10 = c10->distance_m, v01 = c01->distance_m, v11 = c11->distance_m;
  WsdfSample sample;
  sample.distance_m =
      (1.0 - f.y()) * ((1.0 - f.x()) * v00 + f.x() * v10) + f.y() * ((1.0 - f.x()) * v01 + f.x() * v11);
  const double inverse_resolution = 1.0 / geometry_.resolution_m();
  sample.gradient.x() = ((1.0 - f.y()) * (v10 - v00) + f.y() * (v11 - v01)) * inverse_resolution;
  sample.gradient.y() = ((1.0 - f.x()) * (v01 - v00) + f.x() * (v11 - v10)) * inverse_resolution;
  return sample;
}

bool WsdfMap::Evaluate(const Eigen::Vector2d& point_map, double* residual, Eigen::Vector2d* gradient) const {
  const std::optional<WsdfSample> sample = Sample(point_map);
  if (!sample.has_value()) return false;
  *residual = sample->distance_m;
  *gradient = sample->gradient;
  return true;
}

std::size_t WsdfMap::KnownCellCount() const {
  std::size_t count = 0;
  grid_.ForEachCell([&count](const Eigen::Vector2i&, const WsdfCell& cell) {
    if (cell.known()) ++count;
  });
  return count;
}

}  // namespace wsdf
