#include "core/slam/slam_system.h"

#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/core/synthetic_world.h"

namespace wsdf {
namespace {

struct LoopRun {
  std::vector<Pose2D> node_poses;  // optimised, global
  std::vector<Pose2D> node_truth;  // true poses relative to the first one
  SlamBackEndStats stats;
};

// How the back-end's work is run: the batch of loop-closure searches through `parallel_for` (default:
// serially), and DoBackEndWork() after every n-th scan only (a worker that falls behind takes several nodes
// at once).
struct BackEndSchedule {
  ParallelFor parallel_for;
  int work_every_n_scans = 1;
  std::shared_ptr<LoopClosureProposer> proposer;  // loop closures by appearance, if any
};

// Two laps of a circle (radius 2.5 m) round the pillar of the synthetic room, with noisy ranges and odometry
// that under-reports rotation by 10 %. `before_finish` may tamper with the back-end before the last
// optimisation.
LoopRun DriveTwoLaps(FrontEndKind kind, const std::function<void(SlamBackEnd&)>& before_finish = {},
                     double search_distance_m = SlamBackEndOptions().loop_closure_search_distance_m,
                     const BackEndSchedule& schedule = {}) {
  const auto world = testing::SyntheticWorld::Room();
  SlamSystemOptions options;
  options.back_end.loop_closure_search_distance_m = search_distance_m;
  options.front_end.kind = kind;
  options.default_scans_per_submap = 20;
  options.default_submap_min_path_length_m = 0.0;  // the small world: scans alone cut its submaps
  options.back_end.optimize_every_n_nodes = 10;
  options.back_end.min_loop_node_separation = 20;
  options.back_end.loop_closure.window_x_m = 1.0;
  options.back_end.loop_closure.window_y_m = 1.0;
  options.back_end.loop_closure.window_yaw_rad = 0.2;
  SlamSystem slam(options);
  if (schedule.parallel_for) slam.mutable_back_end().SetParallelFor(schedule.parallel_for);
  slam.mutable_back_end().SetLoopClosureProposer(schedule.proposer);
  std::mt19937 rng(7);
  std::normal_distribution<float> range_noise(0.0f, 0.01f);
  const Pose2D start(2.5, -1.5, 0.0);
  Pose2D truth = start, odometry;
  const Pose2D step(0.1, 0.0, 0.04);
  LoopRun run;
  for (int i = 0; i < 314; ++i) {
    LaserScan scan = world.Scan(truth, 360);
    for (float& r : scan.ranges_m) r += range_noise(rng);
    scan.stamp = SensorTimeFromSeconds(10.0 + 0.1 * i);
    const auto result = slam.AddScan(scan, odometry);
    EXPECT_TRUE(result.has_value());
    if (result->node.has_value()) run.node_truth.push_back(start.inverse() * truth);
    if ((i + 1) % schedule.work_every_n_scans == 0) slam.DoBackEndWork();
    truth = truth * step;
    odometry = odometry * Pose2D(step.x(), 0.0, 0.9 * step.yaw());
  }
  if (before_finish) before_finish(slam.mutable_back_end());
  slam.Finish();
  for (std::size_t n = 0; n < slam.back_end().num_nodes(); ++n)
    run.node_poses.push_back(slam.back_end().NodePose(n));
  run.stats = slam.back_end().stats();
  return run;
}

double MaxDistance(const std::vector<Pose2D>& a, const std::vector<Pose2D>& b) {
  double worst_m = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    worst_m = std::max(worst_m, (a[i].translation() - b[i].translation()).norm());
  return worst_m;
}

class SlamLoop : public ::testing::TestWithParam<FrontEndKind> {};

TEST_P(SlamLoop, ClosesTheLoopAndStaysOnTheTruth) {
  const LoopRun run = DriveTwoLaps(GetParam());
  ASSERT_EQ(run.node_poses.size(), run.node_truth.size());
  EXPECT_GT(run.stats.finished_submaps, 3u);
  EXPECT_GT(run.stats.loop_closures_accepted, 0u);
  EXPECT_GT(run.stats.optimizations, 5u);
  // Once a closure to a submap is kept, the next searches against it on the lap run in the small window.
  EXPECT_GT(run.stats.tracked_searches, 0u);
  EXPECT_LT(run.stats.tracked_searches, run.stats.loop_closures_tried);
  EXPECT_LT(MaxDistance(run.node_poses, run.node_truth), 0.08);
}

void ExpectIdenticalPoses(const LoopRun& a, const LoopRun& b) {
  ASSERT_EQ(a.node_poses.size(), b.node_poses.size());
  for (std::size_t i = 0; i < a.node_poses.size(); ++i) {
    ASSERT_EQ(a.node_poses[i].x(), b.node_poses[i].x()) << i;
    ASSERT_EQ(a.node_poses[i].y(), b.node_poses[i].y()) << i;
    ASSERT_EQ(a.node_poses[i].yaw(), b.node_poses[i].yaw()) << i;
  }
  EXPECT_EQ(a.stats.loop_closures_tried, b.stats.loop_closures_tried);
  EXPECT_EQ(a.stats.loop_closures_accepted, b.stats.loop_closures_accepted);
  EXPECT_EQ(a.stats.optimizations, b.stats.optimizations);
}

TEST_P(SlamLoop, TwoRunsGiveIdenticalPoses) {
  ExpectIdenticalPoses(DriveTwoLaps(GetParam()), DriveTwoLaps(GetParam()));
}

// The searches between two optimisations are independent: running them concurrently, in reverse order, or
// in batches of several nodes (a back-end called less often) gives the same graph, bit for bit.
TEST_P(SlamLoop, SearchesGiveTheSameGraphWhateverTheirScheduling) {
  const LoopRun serial = DriveTwoLaps(GetParam());
  ASSERT_GT(serial.stats.loop_closures_accepted, 0u);
  std::size_t jobs_run = 0;
  const ParallelFor threaded_reverse = [&jobs_run](std::size_t count,
                                                   const std::function<void(std::size_t)>& job) {
    std::vector<std::thread> threads;
    for (std::size_t i = count; i-- > 0;) threads.emplace_back([&job, i] { job(i); });
    for (std::thread& thread : threads) thread.join();
    jobs_run += count;
  };
  const LoopRun threaded = DriveTwoLaps(GetParam(), {}, SlamBackEndOptions().loop_closure_search_distance_m,
                                        {threaded_reverse, 1, nullptr});
  EXPECT_EQ(jobs_run, serial.stats.loop_closures_tried);
  ExpectIdenticalPoses(serial, threaded);
  const LoopRun batched = DriveTwoLaps(GetParam(), {}, SlamBackEndOptions().loop_closure_search_distance_m,
                                       {threaded_reverse, 7, nullptr});
  ExpectIdenticalPoses(serial, batched);
}

TEST_P(SlamLoop, FalseLoopClosureDoesNotBendTheMap) {
  const LoopRun honest = DriveTwoLaps(GetParam());
  // Claim that the last node sits 2 m and 30° away from where it is, in the first submap.
  const LoopRun fooled = DriveTwoLaps(GetParam(), [](SlamBackEnd& back_end) {
    back_end.AddLoopClosureForTesting(back_end.num_nodes() - 1, 0, Pose2D(2.0, 0.0, 0.5));
  });
  ASSERT_EQ(honest.node_poses.size(), fooled.node_poses.size());
  EXPECT_LT(MaxDistance(honest.node_poses, fooled.node_poses), 0.05);
}

// The control for the test above: the injected constraint does reach the graph. Repeated often enough, the
// robust loss no longer outweighs it and the map bends.
TEST_P(SlamLoop, FalseLoopClosureRepeatedOftenBendsTheMap) {
  const LoopRun honest = DriveTwoLaps(GetParam());
  const LoopRun fooled = DriveTwoLaps(GetParam(), [](SlamBackEnd& back_end) {
    for (int i = 0; i < 2000; ++i)
      back_end.AddLoopClosureForTesting(back_end.num_nodes() - 1, 0, Pose2D(2.0, 0.0, 0.5));
  });
  EXPECT_GT(MaxDistance(honest.node_poses, fooled.node_poses), 0.2);
}

// Loop-closure candidates are the finished submaps that have a node near the scan, not those whose origin
// is near it: each submap spans ~2 m of the circle, and with a 0.3 m search distance the second lap comes
// within reach of a submap's origin only briefly but of its nodes along all of its span. Measured with 11
// finished submaps: 40 (wsdf-lm) / 44 (hector-gn) searches; 4 / 7 when the distance was to the origin.
//
TEST_P(SlamLoop, CandidatesAreSubmapsWithANodeNearTheScan) {
  const LoopRun run = DriveTwoLaps(GetParam(), {}, 0.3);
  EXPECT_GT(run.stats.finished_submaps, 3u);
  EXPECT_GE(run.stats.loop_closures_tried, 2 * run.stats.finished_submaps);
  EXPECT_GT(run.stats.loop_closures_accepted, 0u);
}

// A stand-in for the bag-of-words proposer: it proposes the oldest submap in its database, at the query's
// pose in the front-end's local frame moved by `offset` (the local frame stays close to the truth on this
// loop, and every submap of the small room sees all of it). It checks what the back-end hands it.
class FakeProposer final : public LoopClosureProposer {
 public:
  explicit FakeProposer(const Pose2D& offset) : offset_(offset) {}

  void AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid) override {
    EXPECT_TRUE(submap->finished());
    EXPECT_EQ(submap->id(), static_cast<int>(poses_.size())) << "submaps arrive in the order they finished";
    poses_.push_back(T_global_grid);
  }
  void SetSubmapPose(int submap_id, const Pose2D& T_global_grid) override {
    ASSERT_LT(static_cast<std::size_t>(submap_id), poses_.size());
    poses_[static_cast<std::size_t>(submap_id)] = T_global_grid;
  }
  std::optional<LoopClosureProposal> Propose(std::shared_ptr<const Submap> query, const Pose2D& T_grid_sensor,
                                             std::span<const Eigen::Vector2d> points_sensor) override {
    EXPECT_TRUE(query->finished());
    EXPECT_GE(query->id(), static_cast<int>(poses_.size())) << "a query is never in the database";
    EXPECT_FALSE(points_sensor.empty());
    ++queries;
    if (poses_.empty()) return std::nullopt;
    return LoopClosureProposal{0, T_grid_sensor * offset_, 1.0};
  }

  int queries = 0;

 private:
  Pose2D offset_;
  std::vector<Pose2D> poses_;
};

// With no candidates by distance at all, the proposals alone close the loop, through the back-end's own
// search around them.
TEST_P(SlamLoop, ProposalsByAppearanceCloseTheLoopWithoutSearchesByDistance) {
  const auto proposer = std::make_shared<FakeProposer>(Pose2D());
  const LoopRun run = DriveTwoLaps(GetParam(), {}, 0.0, {{}, 1, proposer});
  EXPECT_GT(run.stats.finished_submaps, 3u);
  EXPECT_EQ(run.stats.appearance_queries, run.stats.finished_submaps);
  EXPECT_EQ(proposer->queries, static_cast<int>(run.stats.appearance_queries));
  EXPECT_GT(run.stats.appearance_proposals, 0u);
  EXPECT_EQ(run.stats.appearance_closures, run.stats.appearance_proposals);
  EXPECT_EQ(run.stats.loop_closures_accepted, run.stats.appearance_closures);  // none by distance
  EXPECT_LT(MaxDistance(run.node_poses, run.node_truth), 0.08);
}

// A proposal 2 m and 60° off is beyond the back-end's small window round it: its search rejects every one.
TEST_P(SlamLoop, WrongProposalsAreRejectedByTheBackEndsOwnSearch) {
  const LoopRun run =
      DriveTwoLaps(GetParam(), {}, 0.0, {{}, 1, std::make_shared<FakeProposer>(Pose2D(2.0, 0.0, 1.05))});
  EXPECT_GT(run.stats.appearance_proposals, 0u);
  EXPECT_EQ(run.stats.appearance_closures, 0u);
  EXPECT_EQ(run.stats.loop_closures_rejected, run.stats.appearance_proposals);
}

TEST_P(SlamLoop, ProposalsGiveTheSameGraphWhateverTheScheduling) {
  const LoopRun serial = DriveTwoLaps(GetParam(), {}, SlamBackEndOptions().loop_closure_search_distance_m,
                                      {{}, 1, std::make_shared<FakeProposer>(Pose2D())});
  ASSERT_GT(serial.stats.appearance_closures, 0u);
  const LoopRun batched = DriveTwoLaps(GetParam(), {}, SlamBackEndOptions().loop_closure_search_distance_m,
                                       {{}, 7, std::make_shared<FakeProposer>(Pose2D())});
  ExpectIdenticalPoses(serial, batched);
  EXPECT_EQ(serial.stats.appearance_closures, batched.stats.appearance_closures);
}

INSTANTIATE_TEST_SUITE_P(BothFrontEnds, SlamLoop,
                         ::testing::Values(FrontEndKind::kWsdfLm, FrontEndKind::kHectorGn),
                         [](const ::testing::TestParamInfo<FrontEndKind>& param_info) {
                           return param_info.param == FrontEndKind::kWsdfLm ? "WsdfLm" : "HectorGn";
                         });

}  // namespace
}  // namespace wsdf
