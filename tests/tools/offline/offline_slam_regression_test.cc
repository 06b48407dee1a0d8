// End-to-end regression guard for `wsdf-offline --slam`: the whole system (submaps, branch-and-bound loop
// closure, pose graph) on the first 600 scans of the real MIT CSAIL log, scored with the Freiburg relations
// inside them; determinism: two runs, one on a single thread and one with the back-end on its own thread
// and its searches spread over three, give bit-identical trajectories; and the whole intel log with its
// odometry made to drift (docs/BENCHMARKS.md §9.14, §9.16), scored by ATE against its corrected poses.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "core/evaluation/ate_metric.h"
#include "core/evaluation/relations_metric.h"
#include "daemon/files/relations_file.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "tools/carmen_drift/drift_carmen_log.h"
#include "tools/offline/slam_offline_runner.h"

namespace wsdf {
namespace {

constexpr std::size_t kScans = 600;

TEST(CsailSlamPrefix, StaysWithinMeasuredBoundAndIsDeterministic) {
  const carmen::CarmenLog log = carmen::ReadCarmenLog(WSDF_TEST_DATA_DIR "/carmen/mit-csail.clf");
  const double last_s = log.scans[kScans - 1].ipc_timestamp_s + 1e-3;
  std::vector<Relation> relations;
  for (const Relation& r : ReadRelations(WSDF_TEST_DATA_DIR "/carmen/mit-csail.relations")) {
    if (std::max(r.t1_s, r.t2_s) <= last_s) relations.push_back(r);
  }
  ASSERT_GT(relations.size(), 200u);
  SlamSystemOptions options;
  SlamOfflineRunner first(options, kScans, 1), second(options, kScans, 3);
  first.Run(log, [](std::size_t, std::size_t, const FrontEndResult&) {});
  second.Run(log, [](std::size_t, std::size_t, const FrontEndResult&) {});
  ASSERT_EQ(first.trajectory().size(), kScans);
  ASSERT_EQ(second.trajectory().size(), kScans);
  for (std::size_t i = 0; i < kScans; ++i) {
    ASSERT_EQ(first.trajectory()[i].pose.x(), second.trajectory()[i].pose.x()) << i;
    ASSERT_EQ(first.trajectory()[i].pose.y(), second.trajectory()[i].pose.y()) << i;
    ASSERT_EQ(first.trajectory()[i].pose.yaw(), second.trajectory()[i].pose.yaw()) << i;
  }
  const SlamBackEndStats& stats = first.slam_report().back_end;
  EXPECT_EQ(stats.loop_closures_accepted, second.slam_report().back_end.loop_closures_accepted);
  const RelationsMetricResult result =
      ComputeRelationsMetric(relations, TrajectoryIndex(first.trajectory()), RelationsMetricOptions{});
  std::printf(
      "--slam wsdf-lm: %zu relations, %.4f m / %.3f deg; loop closures %zu/%zu accepted; %zu submaps\n",
      result.all.matched, result.all.translation_m.mean, result.all.rotation_deg.mean,
      stats.loop_closures_accepted, stats.loop_closures_tried, stats.submaps);
  EXPECT_EQ(result.all.matched, relations.size());
  EXPECT_GT(stats.loop_closures_accepted, 0u);
  // Measured 2026-12-15: 0.0243 m / 0.413° over these 324 relations, 6 of 102 loop closures accepted;
  // with the voxel-filtered branch and bound (§9.1) 0.0243 m / 0.416°, 4 of 105.
  EXPECT_LT(result.all.translation_m.mean, 0.030);
  EXPECT_LT(result.all.rotation_deg.mean, 0.5);
}

// Node poses after running SlamSystem over the first `scans` scans; `tamper` runs before the final
// optimisation.
std::vector<Pose2D> RunSlam(const carmen::CarmenLog& log, std::size_t scans,
                            const std::function<void(SlamBackEnd&)>& tamper) {
  SlamSystem slam(SlamSystemOptions{});
  for (std::size_t i = 0; i < scans; ++i) {
    slam.AddScan(log.scans[i].scan, log.scans[i].odometry_pose);
    slam.DoBackEndWork();
  }
  if (tamper) tamper(slam.mutable_back_end());
  slam.Finish();
  std::vector<Pose2D> poses;
  for (std::size_t n = 0; n < slam.back_end().num_nodes(); ++n) poses.push_back(slam.back_end().NodePose(n));
  return poses;
}

TEST(CsailSlamPrefix, FalseLoopClosureDoesNotBendTheMap) {
  const carmen::CarmenLog log = carmen::ReadCarmenLog(WSDF_TEST_DATA_DIR "/carmen/mit-csail.clf");
  const std::vector<Pose2D> honest = RunSlam(log, 400, {});
  // Claim that the last scan was seen 3 m and 40° off, in the first submap (a wrong closure).
  const std::vector<Pose2D> fooled = RunSlam(log, 400, [](SlamBackEnd& back_end) {
    back_end.AddLoopClosureForTesting(back_end.num_nodes() - 1, 0, Pose2D(3.0, 1.0, 0.7));
  });
  ASSERT_EQ(honest.size(), fooled.size());
  double worst_m = 0.0;
  for (std::size_t i = 0; i < honest.size(); ++i)
    worst_m = std::max(worst_m, (honest[i].translation() - fooled[i].translation()).norm());
  std::printf("false closure moved the nodes by at most %.4f m\n", worst_m);
  EXPECT_LT(worst_m, 0.05);
}

// intel@V of bench/drifting_variants.txt (scale −2.5 %, heading bias −3°/m, noise, 10 % of the scans
// dropped), built in memory by wsdf-carmen-drift's own DriftCarmenLog. It skips the tool's text log
// (ranges, poses and stamps printed to a few decimals), and that is enough to turn the close call of §9.16
// the other way: this one ends at 0.164 m with σ_t 0.6 m or 0.5 m. The written log is checked by
// OfflineCli.DriftingIntelVBelowHalfAMetre.
TEST(DriftingIntelSlam, IntelVEndsBelowHalfAMetre) {
  const carmen::CarmenLog corrected =
      carmen::ReadCarmenLog(WSDF_TEST_DATA_DIR "/carmen-corrected/intel-corrected.log.gz");
  OdometryDriftOptions drift;
  drift.scale_error = -0.025;
  drift.heading_bias_deg_per_m = -3.0;
  drift.noise_m_per_m = 0.02;
  drift.noise_deg_per_m = 0.5;
  drift.drop_probability = 0.1;
  drift.seed = 301;
  const carmen::CarmenLog log = DriftCarmenLog(corrected, drift).log;
  std::vector<StampedPose2D> reference;
  for (const carmen::CarmenScan& scan : log.scans)
    reference.push_back({scan.ipc_timestamp_s, scan.logged_pose});
  ASSERT_GT(log.scans.size(), 800u);
  SlamOfflineRunner runner(SlamSystemOptions{}, log.scans.size(), 1);
  runner.Run(log, [](std::size_t, std::size_t, const FrontEndResult&) {});
  const AteResult ate = ComputeAte(runner.trajectory(), TrajectoryIndex(reference), AteOptions{});
  ASSERT_TRUE(ate.ok()) << ate.error;
  std::printf("intel@V --slam: ATE %.4f m RMSE (max %.4f m) over %zu poses\n", ate.translation_m.rmse,
              ate.translation_m.max, ate.matched);
  EXPECT_EQ(ate.matched, runner.trajectory().size());  // all but 3 out-of-order scans
  EXPECT_GT(ate.matched, 800u);
  // Measured 2026-12-25: 0.164 m (the prior's σ_t at 0.5 m and at 0.6 m).
  EXPECT_LT(ate.translation_m.rmse, 0.5);
}

}  // namespace
}  // namespace wsdf
