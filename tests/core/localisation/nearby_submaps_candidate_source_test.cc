#include "core/localisation/nearby_submaps_candidate_source.h"

#include <set>

#include <gtest/gtest.h>

#include "core/localisation/scan_grid_score.h"
#include "tests/core/slam/synthetic_slam_state.h"

namespace wsdf {
namespace {

TEST(NearbySubmapsCandidateSource, GoesRoundTheSubmapsNearTheHintNearestFirst) {
  const SlamState map = testing::MakeSyntheticSlamState(FrontEndKind::kWsdfLm, 60);
  ASSERT_GE(map.submaps.size(), 3u);
  NearbySubmapsCandidateSource source(100.0, 2);
  const Pose2D hint(SubmapCentreGlobal(map.submaps[1]), 0.0);
  const auto first = source.Candidates(map, {}, hint);
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].submap_index, 1u);  // its own centre is nearest
  EXPECT_FALSE(first[0].T_global_base_guess.has_value());
  std::set<std::size_t> seen;
  for (int call = 0; call < 4; ++call)
    for (const RelocalisationCandidate& c : source.Candidates(map, {}, hint)) seen.insert(c.submap_index);
  EXPECT_EQ(seen.size(), map.submaps.size());  // round-robin reaches every nearby submap
  NearbySubmapsCandidateSource none(0.0, 2);
  EXPECT_TRUE(none.Candidates(map, {}, Pose2D(1000.0, 0.0, 0.0)).empty());
  NearbySubmapsCandidateSource all(0.0, 100);
  EXPECT_EQ(all.Candidates(map, {}, std::nullopt).size(), map.submaps.size());  // no hint: everywhere
}

}  // namespace
}  // namespace wsdf
