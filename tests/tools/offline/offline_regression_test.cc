// End-to-end regression guard: the front-ends on the first 300 scans of the real MIT CSAIL log, scored with
// the Freiburg relations that fall inside them. The bounds were measured (see the constants) with margin; a
// change that degrades matching trips them.
#include <algorithm>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/evaluation/relations_metric.h"
#include "daemon/files/relations_file.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "tools/offline/offline_runner.h"

namespace wsdf {
namespace {

constexpr std::size_t kScans = 300;

class CsailPrefix : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    log_ = new carmen::CarmenLog(carmen::ReadCarmenLog(WSDF_TEST_DATA_DIR "/carmen/mit-csail.clf"));
    const double last_s = log_->scans[kScans - 1].ipc_timestamp_s + 1e-3;
    relations_ = new std::vector<Relation>;
    for (const Relation& r : ReadRelations(WSDF_TEST_DATA_DIR "/carmen/mit-csail.relations")) {
      if (std::max(r.t1_s, r.t2_s) <= last_s) relations_->push_back(r);
    }
  }
  static void TearDownTestSuite() {
    delete log_;
    delete relations_;
  }

  static RelationsMetricResult Score(const std::vector<StampedPose2D>& trajectory) {
    return ComputeRelationsMetric(*relations_, TrajectoryIndex(trajectory), RelationsMetricOptions{});
  }

  static RelationsMetricResult Run(FrontEndKind kind) {
    FrontEndOptions options;
    options.kind = kind;
    OfflineRunner runner(options, kScans);
    runner.Run(*log_, [](std::size_t, std::size_t, const FrontEndResult&) {});
    EXPECT_EQ(runner.trajectory().size(), kScans);
    EXPECT_EQ(runner.report().front_end.out_of_order, 0u);
    return Score(runner.trajectory());
  }

  static RelationsMetricResult Odometry() {
    std::vector<StampedPose2D> trajectory;
    for (std::size_t i = 0; i < kScans; ++i) {
      trajectory.push_back({log_->scans[i].ipc_timestamp_s, *log_->scans[i].odometry_pose});
    }
    return Score(trajectory);
  }

  static carmen::CarmenLog* log_;
  static std::vector<Relation>* relations_;
};

carmen::CarmenLog* CsailPrefix::log_ = nullptr;
std::vector<Relation>* CsailPrefix::relations_ = nullptr;

TEST_F(CsailPrefix, WsdfLmStaysWithinMeasuredBound) {
  ASSERT_GT(relations_->size(), 100u);
  const RelationsMetricResult wsdf = Run(FrontEndKind::kWsdfLm);
  const RelationsMetricResult odometry = Odometry();
  EXPECT_EQ(wsdf.all.unmatched, 0u);
  EXPECT_EQ(wsdf.all.matched, relations_->size());
  std::printf("wsdf-lm: %zu relations, %.4f m / %.3f deg; odometry %.4f m / %.3f deg; long %zu\n",
              wsdf.all.matched, wsdf.all.translation_m.mean, wsdf.all.rotation_deg.mean,
              odometry.all.translation_m.mean, odometry.all.rotation_deg.mean, wsdf.long_relations.matched);
  // Measured 2026-12-13: 0.0233 m / 0.412° mean over these 154 relations (raw odometry: 0.0526 m / 4.296°).
  EXPECT_LT(wsdf.all.translation_m.mean, 0.035);
  EXPECT_LT(wsdf.all.rotation_deg.mean, 0.6);
  EXPECT_LT(wsdf.all.translation_m.mean, 0.6 * odometry.all.translation_m.mean);
  EXPECT_LT(wsdf.all.rotation_deg.mean, 0.2 * odometry.all.rotation_deg.mean);
}

TEST_F(CsailPrefix, HectorBaselineStaysWithinMeasuredBound) {
  const RelationsMetricResult hector = Run(FrontEndKind::kHectorGn);
  EXPECT_EQ(hector.all.matched, relations_->size());
  std::printf("hector-gn: %.4f m / %.3f deg\n", hector.all.translation_m.mean, hector.all.rotation_deg.mean);
  // Measured 2026-12-13: 0.0222 m / 0.375° mean over these relations.
  EXPECT_LT(hector.all.translation_m.mean, 0.035);
  EXPECT_LT(hector.all.rotation_deg.mean, 0.6);
}

}  // namespace
}  // namespace wsdf
