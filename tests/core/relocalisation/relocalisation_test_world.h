#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/front_end/scan_filter.h"
#include "core/matching/probability_grid.h"
#include "core/matching/wsdf_lm_matcher.h"
#include "core/relocalisation/orb_descriptor.h"
#include "core/relocalisation/query_map_builder.h"
#include "core/relocalisation/submap_feature_extractor.h"
#include "core/relocalisation/vocabulary.h"
#include "core/submaps/submap.h"
#include "tests/core/synthetic_world.h"

namespace wsdf::testing {

/// Rooms of distinct shapes, `spacing_m` apart along x, for relocalisation tests. Header-only test utility.
inline SyntheticWorld DistinctRooms(int count, double spacing_m) {
  SyntheticWorld world;
  for (int r = 0; r < count; ++r) {
    const double x = r * spacing_m;
    const double w = 8.0 + 1.5 * r, h = 6.0 + (r % 3);
    // An outline with r-dependent notches and pillars so that every room looks different.
    world.AddPolygon({{x, 0},
                      {x + w, 0},
                      {x + w, h * 0.4},
                      {x + w + 1.0 + 0.3 * r, h * 0.4},
                      {x + w + 1.0 + 0.3 * r, h * 0.4 + 1.2},
                      {x + w, h * 0.4 + 1.2},
                      {x + w, h},
                      {x + 2.0 + 0.5 * r, h},
                      {x + 2.0 + 0.5 * r, h + 1.0 + 0.2 * r},
                      {x + 0.5, h + 1.0 + 0.2 * r},
                      {x + 0.5, h},
                      {x, h}});
    world.AddPolygon({{x + 2.0 + 0.4 * r, 1.5},
                      {x + 2.8 + 0.4 * r, 1.5},
                      {x + 2.8 + 0.4 * r, 2.2 + 0.2 * r},
                      {x + 2.0 + 0.4 * r, 2.2 + 0.2 * r}});
    if (r % 2 == 1)
      world.AddPolygon({{x + w - 2.5, h - 2.0}, {x + w - 1.5, h - 2.5}, {x + w - 1.8, h - 1.2}});
    // Clutter of random shapes and angles (seeded per room): what makes real rooms tell apart.
    std::mt19937 rng(1234u + static_cast<unsigned>(r));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 7; ++k) {
      const Eigen::Vector2d c(x + 1.0 + u(rng) * (w - 2.0), 0.8 + u(rng) * (h - 1.6));
      if ((c - Eigen::Vector2d(x + 4.0, 3.0)).norm() < 1.8) continue;  // keep the middle free for the poses
      const int corners = 3 + static_cast<int>(u(rng) * 3.0);
      const double yaw = u(rng) * 6.28, size = 0.25 + 0.35 * u(rng);
      std::vector<Eigen::Vector2d> polygon;
      for (int i = 0; i < corners; ++i) {
        const double a = yaw + 6.283185307179586 * i / corners + 0.4 * (u(rng) - 0.5);
        const double radius = size * (0.6 + 0.8 * u(rng));
        polygon.push_back(c + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      world.AddPolygon(polygon);
    }
  }
  return world;
}

/// The same room `count` times, `spacing_m` apart: places that no map can tell apart.
inline SyntheticWorld IdenticalRooms(int count, double spacing_m) {
  SyntheticWorld world;
  for (int r = 0; r < count; ++r) {
    const double x = r * spacing_m;
    world.AddPolygon(
        {{x, 0}, {x + 9, 0}, {x + 9, 3}, {x + 10.5, 3}, {x + 10.5, 4.5}, {x + 9, 4.5}, {x + 9, 7}, {x, 7}});
    world.AddPolygon({{x + 2.5, 2}, {x + 3.5, 2}, {x + 3.5, 2.8}, {x + 2.5, 2.8}});
  }
  return world;
}

/// Poses around a room's centre (sensor poses, world frame).
inline std::vector<Pose2D> PosesInRoom(const Eigen::Vector2d& centre, int count, double yaw0_rad) {
  std::vector<Pose2D> poses;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * std::numbers::pi * i / count;
    poses.emplace_back(centre + Eigen::Vector2d(1.2 * std::cos(a), 0.8 * std::sin(a)), yaw0_rad + 0.3 * i);
  }
  return poses;
}

/// A finished submap of scans taken at `poses` (world frame = the submap's grid frame).
inline std::shared_ptr<const Submap> SubmapFromScans(const SyntheticWorld& world, int id,
                                                     const std::vector<Pose2D>& poses) {
  auto submap = std::make_shared<Submap>(
      id, poses.front(), std::make_unique<WsdfLmMatcher>(WsdfLmMatcherOptions{}), OccupancyGridOptions{});
  for (const Pose2D& pose : poses) {
    const FilteredScan filtered = FilterScan(world.Scan(pose), ScanFilterOptions{});
    submap->Insert(filtered.points_sensor, filtered.ranges_m, pose);
  }
  submap->Finish();
  return submap;
}

/// One submap per room of `world` (ids 0, 1, ...), and a vocabulary trained on the same submaps (a closed
/// world).
struct RoomSubmaps {
  std::vector<std::shared_ptr<const Submap>> submaps;
  std::shared_ptr<const Vocabulary> vocabulary;
};

inline RoomSubmaps BuildRoomSubmaps(const SyntheticWorld& world, int rooms, double spacing_m) {
  RoomSubmaps map;
  std::vector<std::vector<OrbDescriptor>> documents;
  const SubmapFeatureExtractor extractor{SubmapFeatureOptions{}};
  for (int r = 0; r < rooms; ++r) {
    map.submaps.push_back(
        SubmapFromScans(world, r, PosesInRoom(Eigen::Vector2d(r * spacing_m + 4.0, 3.0), 8, 0.1 * r)));
    documents.push_back(
        extractor.Extract(ProbabilityGrid::FromOccupancyGrid(map.submaps.back()->grid())).descriptors);
  }
  VocabularyOptions options;
  options.branching = 8;
  options.depth = 3;
  map.vocabulary = std::make_shared<Vocabulary>(Vocabulary::Train(documents, options));
  return map;
}

/// A query window: scans along a short path with perfect odometry.
inline std::vector<QueryMapBuilder::Scan> QueryScans(const SyntheticWorld& world, const Pose2D& start,
                                                     int count) {
  std::vector<QueryMapBuilder::Scan> scans;
  for (int i = 0; i < count; ++i) {
    const Pose2D pose = start * Pose2D(0.08 * i, 0.0, 0.02 * i);
    QueryMapBuilder::Scan s{world.Scan(pose), pose};
    s.scan.stamp = SensorTimeFromSeconds(1.0 + 0.2 * i);
    scans.push_back(std::move(s));
  }
  return scans;
}

/// Random descriptors around `centres` with `flips` random bit flips each (a clustered training set).
inline std::vector<OrbDescriptor> ClusteredDescriptors(int centres, int per_centre, int flips,
                                                       unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<OrbDescriptor> out;
  for (int c = 0; c < centres; ++c) {
    OrbDescriptor centre;
    for (auto& b : centre) b = static_cast<std::uint8_t>(rng() & 0xffu);
    for (int i = 0; i < per_centre; ++i) {
      OrbDescriptor d = centre;
      for (int f = 0; f < flips; ++f) {
        const unsigned bit = rng() % 256u;
        d[bit / 8] = static_cast<std::uint8_t>(d[bit / 8] ^ (1u << (bit % 8)));
      }
      out.push_back(d);
    }
  }
  return out;
}

}  // namespace wsdf::testing
