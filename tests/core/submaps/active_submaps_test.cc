#include "core/submaps/active_submaps.h"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "core/front_end/front_end.h"
#include "core/front_end/scan_filter.h"
#include "core/matching/wsdf_lm_matcher.h"
#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

// Checksum of everything a finished submap holds that a write could change.
struct SubmapFingerprint {
  std::size_t scans;
  std::size_t bytes;
  double probability_sum;
  bool operator==(const SubmapFingerprint&) const = default;
};

SubmapFingerprint Fingerprint(const Submap& submap) {
  double sum = 0.0;
  for (int y = -100; y <= 200; y += 3)
    for (int x = -100; x <= 200; x += 3) sum += submap.grid().Probability(Eigen::Vector2i(x, y));
  return {submap.num_scans(), submap.MemoryBytes(), sum};
}

class ActiveSubmapsTest : public ::testing::Test {
 protected:
  ActiveSubmapsTest() {
    options_.scans_per_submap = 6;
    submaps_ = std::make_unique<ActiveSubmaps>(
        options_, [] { return std::make_unique<WsdfLmMatcher>(WsdfLmMatcherOptions{}); });
  }
  SubmapInsertion InsertAt(const Pose2D& T_local_sensor) {
    const FilteredScan scan = FilterScan(world_.Scan(T_local_sensor), ScanFilterOptions{});
    return submaps_->Insert(scan.points_sensor, scan.ranges_m, T_local_sensor);
  }

  testing::SyntheticWorld world_ = testing::SyntheticWorld::Room();
  SubmapOptions options_;
  std::unique_ptr<ActiveSubmaps> submaps_;
};

TEST_F(ActiveSubmapsTest, TwoOverlappingSubmapsEachTakeNScans) {
  EXPECT_EQ(submaps_->matching_map(), nullptr);
  std::vector<std::shared_ptr<const Submap>> finished;
  std::vector<std::size_t> inserted_into;
  for (int i = 0; i < 15; ++i) {
    const SubmapInsertion insertion = InsertAt(Pose2D(-1.0 + 0.2 * i, 0.0, 0.05 * i));
    inserted_into.push_back(insertion.submaps.size());
    if (insertion.finished) finished.push_back(insertion.finished);
  }
  // Scans 0-2 go into submap 0 only; from scan 3 on every scan goes into two submaps.
  EXPECT_EQ(inserted_into, (std::vector<std::size_t>{1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2}));
  ASSERT_EQ(finished.size(), 4u);  // after scans 5, 8, 11 and 14 (ids 0-3); 4 is active
  for (std::size_t i = 0; i < finished.size(); ++i) {
    EXPECT_EQ(finished[i]->id(), static_cast<int>(i));
    EXPECT_TRUE(finished[i]->finished());
    EXPECT_EQ(finished[i]->num_scans(), 6u);
  }
  EXPECT_EQ(submaps_->num_submaps_created(), 5);
  // Submap 1 started at scan 3: its origin is that scan's pose.
  EXPECT_NEAR(finished[1]->T_local_submap().x(), -0.4, 1e-12);
}

TEST_F(ActiveSubmapsTest, FinishedSubmapIsNeverWrittenAgain) {
  std::shared_ptr<const Submap> first;
  int i = 0;
  for (; !first; ++i) first = InsertAt(Pose2D(-1.0 + 0.2 * i, 0.1 * i, 0.0)).finished;
  const SubmapFingerprint frozen = Fingerprint(*first);
  // Scans from a new place that would change the first submap's cells if they reached it.
  for (int k = 0; k < 20; ++k) InsertAt(Pose2D(4.0, -2.0 + 0.2 * k, 0.3 * k));
  EXPECT_EQ(Fingerprint(*first), frozen);
  EXPECT_NE(submaps_->matching_map(), &first->matcher());
}

// Scans along x, `step_m` apart, into submaps with `options`; the number of scans in each finished submap and
// the scan index at which each submap started.
struct SubmapCuts {
  std::vector<std::size_t> finished_scans;
  std::vector<int> started_at;
};

SubmapCuts CutsAlongX(const SubmapOptions& options, double step_m, int scans) {
  const auto world = testing::SyntheticWorld::Room();
  ActiveSubmaps submaps(options, [] { return std::make_unique<WsdfLmMatcher>(WsdfLmMatcherOptions{}); });
  SubmapCuts cuts;
  for (int i = 0; i < scans; ++i) {
    const Pose2D T_local_sensor(-1.0 + step_m * i, 0.0, 0.0);
    const FilteredScan scan = FilterScan(world.Scan(T_local_sensor), ScanFilterOptions{});
    const int before = submaps.num_submaps_created();
    const SubmapInsertion insertion = submaps.Insert(scan.points_sensor, scan.ranges_m, T_local_sensor);
    if (submaps.num_submaps_created() > before) cuts.started_at.push_back(i);
    if (insertion.finished) cuts.finished_scans.push_back(insertion.finished->num_scans());
  }
  return cuts;
}

TEST(SubmapOptions, RejectsANegativePathAndACapBelowTheScans) {
  SubmapOptions options;
  options.scans_per_submap = 6;
  EXPECT_EQ(options.Validate(), "");
  options.min_path_length_m = -1.0;
  EXPECT_NE(options.Validate(), "");
  options.min_path_length_m = 2.0;
  options.max_scans_per_submap = 5;
  EXPECT_NE(options.Validate(), "");
  options.max_scans_per_submap = 6;
  EXPECT_EQ(options.Validate(), "");
}

TEST(ActiveSubmapsByPath, DenseScansMakeSubmapsThatSpanTheMinimumPath) {
  SubmapOptions options;
  options.scans_per_submap = 6;
  options.min_path_length_m = 2.0;
  // 0.125 m apart (exact in binary): n scans span 0.125·(n − 1) m. A submap finishes with 17 scans (2.0 m),
  // and the next starts once the newer one holds 9 (1.0 m), not 3 as the count alone would have it.
  const SubmapCuts cuts = CutsAlongX(options, 0.125, 60);
  EXPECT_EQ(cuts.started_at, (std::vector<int>{0, 9, 18, 27, 36, 45, 54}));
  EXPECT_EQ(cuts.finished_scans, (std::vector<std::size_t>(5, 17)));
}

TEST(ActiveSubmapsByPath, SparseScansFinishByTheScanCountAsWithoutAPath) {
  SubmapOptions by_scans;
  by_scans.scans_per_submap = 6;
  SubmapOptions by_path = by_scans;
  by_path.min_path_length_m = 2.0;
  // 0.5 m apart: 6 scans already span 2.5 m, so the count decides alone.
  const SubmapCuts with_path = CutsAlongX(by_path, 0.5, 15);
  EXPECT_EQ(with_path.started_at, CutsAlongX(by_scans, 0.5, 15).started_at);
  EXPECT_EQ(with_path.finished_scans, (std::vector<std::size_t>{6, 6, 6, 6}));
}

TEST(ActiveSubmapsByPath, ARobotStandingStillFinishesSubmapsAtTheCap) {
  SubmapOptions options;
  options.scans_per_submap = 6;
  options.min_path_length_m = 2.0;
  options.max_scans_per_submap = 10;
  // No path at all: the cap of 10 finishes each submap, and the next starts at half of it.
  const SubmapCuts cuts = CutsAlongX(options, 0.0, 26);
  EXPECT_EQ(cuts.started_at, (std::vector<int>{0, 5, 10, 15, 20, 25}));
  EXPECT_EQ(cuts.finished_scans, (std::vector<std::size_t>{10, 10, 10, 10}));
}

TEST(SubmapOptions, RejectsANegativeMaximumPathOneBelowTheMinimumAndTooFewScans) {
  SubmapOptions options;
  options.scans_per_submap = 6;
  options.max_path_length_m = -1.0;
  EXPECT_NE(options.Validate(), "");
  options.max_path_length_m = 2.0;
  options.min_path_length_m = 3.0;
  EXPECT_NE(options.Validate(), "");
  options.min_path_length_m = 0.0;
  options.min_scans_per_submap = 1;
  EXPECT_NE(options.Validate(), "");
  options.min_scans_per_submap = 2;
  EXPECT_EQ(options.Validate(), "");
}

TEST(ActiveSubmapsByPath, SparseScansFinishAtTheMaximumPathBeforeTheScanCount) {
  SubmapOptions options;
  options.scans_per_submap = 12;
  options.max_path_length_m = 2.0;
  options.min_scans_per_submap = 3;
  // 0.5 m apart: 5 scans span 2.0 m, so a submap finishes with 5 scans instead of 12, and the next starts
  // once the newer one spans 1.0 m (3 scans) instead of holding 6.
  const SubmapCuts cuts = CutsAlongX(options, 0.5, 20);
  EXPECT_EQ(cuts.started_at, (std::vector<int>{0, 3, 6, 9, 12, 15, 18}));
  EXPECT_EQ(cuts.finished_scans, (std::vector<std::size_t>(6, 5)));
}

TEST(ActiveSubmapsByPath, TheMaximumPathNeverFinishesASubmapBelowItsMinimumScans) {
  SubmapOptions options;
  options.scans_per_submap = 12;
  options.max_path_length_m = 2.0;
  options.min_scans_per_submap = 6;
  // 1 m apart: the path is reached at 3 scans, but a submap needs 6 (and 3 before the next one starts).
  const SubmapCuts cuts = CutsAlongX(options, 1.0, 16);
  EXPECT_EQ(cuts.started_at, (std::vector<int>{0, 3, 6, 9, 12, 15}));
  EXPECT_EQ(cuts.finished_scans, (std::vector<std::size_t>(4, 6)));
}

TEST(ActiveSubmapsByPath, DenseScansFinishByTheScanCountBeforeTheMaximumPath) {
  SubmapOptions by_scans;
  by_scans.scans_per_submap = 6;
  SubmapOptions by_path = by_scans;
  by_path.max_path_length_m = 2.0;
  by_path.min_scans_per_submap = 3;
  // 0.125 m apart: 6 scans span 0.625 m, far below the maximum.
  const SubmapCuts with_path = CutsAlongX(by_path, 0.125, 30);
  const SubmapCuts without = CutsAlongX(by_scans, 0.125, 30);
  EXPECT_EQ(with_path.started_at, without.started_at);
  EXPECT_EQ(with_path.finished_scans, without.finished_scans);
}

TEST(FrontEndWithSubmaps, TracksAndReportsFinishedSubmaps) {
  const auto world = testing::SyntheticWorld::Room();
  FrontEndOptions options;
  options.submaps.scans_per_submap = 8;
  FrontEnd front_end(options);
  Pose2D truth(-1.0, 0.0, 0.0), odometry;
  const Pose2D step(0.1, 0.0, 0.04);
  int finished = 0;
  double worst_m = 0.0;
  for (int i = 0; i < 60; ++i) {
    LaserScan scan = world.Scan(truth, 360);
    scan.stamp = SensorTimeFromSeconds(100.0 + 0.2 * i);
    const auto result = front_end.AddScan(scan, odometry);
    ASSERT_TRUE(result.has_value());
    EXPECT_EQ(result->inserted, !result->submap_insertion.submaps.empty());
    if (result->submap_insertion.finished) ++finished;
    worst_m = std::max(
        worst_m,
        (result->T_map_base.translation() - (Pose2D(-1, 0, 0).inverse() * truth).translation()).norm());
    truth = truth * step;
    odometry = odometry * Pose2D(0.95 * step.x(), 0.0, 0.85 * step.yaw());
  }
  EXPECT_LT(worst_m, 0.05);
  EXPECT_GE(finished, 2);
}

}  // namespace
}  // namespace wsdf
