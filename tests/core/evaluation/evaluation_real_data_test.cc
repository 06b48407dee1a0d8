// The relations metric on the real MIT CSAIL log and relations (tests/data/carmen, provenance in its
// README.md): the raw odometry (the FLASER odometry triple) must reproduce the baseline of
// REFERENCES.md §1.3: mean 1.681 m (std 5.29, max 22.97), rotation 5.07 deg; long relations (> 20 s,
// 126 of them) 15.364 m / 23.3 deg.
#include <gtest/gtest.h>

#include "core/evaluation/relations_metric.h"
#include "daemon/files/relations_file.h"
#include "drivers/carmen/carmen_log_reader.h"
#include "drivers/carmen/carmen_trajectory.h"

namespace wsdf {
namespace {

const std::filesystem::path kData = WSDF_TEST_DATA_DIR;

TEST(EvaluationRealDataTest, MitCsailRawOdometryReproducesThePublishedBaseline) {
  const carmen::CarmenLog log = carmen::ReadCarmenLog(kData / "carmen" / "mit-csail.clf");
  ASSERT_EQ(log.odometry_source, carmen::CarmenLog::OdometrySource::kLaserMessage);
  const TrajectoryIndex odometry(carmen::OdometryTrajectory(log, nullptr));
  const std::vector<Relation> relations = ReadRelations(kData / "carmen" / "mit-csail.relations");
  ASSERT_EQ(relations.size(), 1172u);

  const RelationsMetricResult result = ComputeRelationsMetric(relations, odometry, {});
  EXPECT_EQ(result.all.matched, 1172u);
  EXPECT_EQ(result.all.unmatched, 0u);
  EXPECT_NEAR(result.all.translation_m.mean, 1.681, 0.0005);
  EXPECT_NEAR(result.all.translation_m.std_dev, 5.29, 0.005);
  EXPECT_NEAR(result.all.translation_m.max, 22.97, 0.005);
  EXPECT_NEAR(result.all.rotation_deg.mean, 5.07, 0.005);
  EXPECT_EQ(result.long_relations.matched, 126u);
  EXPECT_NEAR(result.long_relations.translation_m.mean, 15.364, 0.0005);
  EXPECT_NEAR(result.long_relations.rotation_deg.mean, 23.3, 0.05);
}

}  // namespace
}  // namespace wsdf
