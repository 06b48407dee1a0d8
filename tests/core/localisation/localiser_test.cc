#include "core/localisation/localiser.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/matching/hector_gn_matcher.h"
#include "core/matching/wsdf_lm_matcher.h"
#include "tests/core/slam/synthetic_slam_state.h"

namespace wsdf {
namespace {

/// The map of 60 scans of the synthetic lap (its nodes are within 1 cm of the truth up to scan 53; the
/// front-end drifts after that without a loop closure, so the tests localise over scans 0 to 50).
const SlamState& Map(FrontEndKind kind) {
  static const SlamState wsdf = testing::MakeSyntheticSlamState(FrontEndKind::kWsdfLm, 60);
  static const SlamState hector = testing::MakeSyntheticSlamState(FrontEndKind::kHectorGn, 60);
  return kind == FrontEndKind::kWsdfLm ? wsdf : hector;
}

/// The map frame is the room's frame moved to the first scan of the mapping lap.
Pose2D TruthInMap(int i) { return testing::SyntheticLapPose(0).inverse() * testing::SyntheticLapPose(i); }

LaserScan ScanAt(int i, std::mt19937* rng) {
  static const auto world = testing::SyntheticWorld::Room();
  std::normal_distribution<float> noise(0.0f, 0.01f);
  LaserScan scan = world.Scan(testing::SyntheticLapPose(i), 360);
  for (float& r : scan.ranges_m) r += noise(*rng);
  scan.stamp = SensorTimeFromSeconds(100.0 + 0.1 * i);
  return scan;
}

/// Every cell value of every submap (grid and matcher pyramid), to prove that nothing wrote them.
std::vector<float> CellFingerprint(const SlamState& state) {
  std::vector<float> values;
  for (const SlamStateSubmap& saved : state.submaps) {
    saved.submap->grid().cells().ForEachCell([&values](const Eigen::Vector2i&, const OccupancyCell& cell) {
      values.push_back(cell.log_odds);
      values.push_back(static_cast<float>(cell.last_update));
    });
    if (const auto* wsdf = dynamic_cast<const WsdfLmMatcher*>(&saved.submap->matcher())) {
      for (int l = 0; l < wsdf->levels(); ++l) {
        wsdf->level(l).cells().ForEachCell([&values](const Eigen::Vector2i&, const WsdfCell& cell) {
          values.insert(values.end(), {cell.distance_m, cell.weight, cell.max_update_weight});
        });
      }
    }
    if (const auto* hector = dynamic_cast<const HectorGnMatcher*>(&saved.submap->matcher())) {
      for (int l = 0; l < hector->levels(); ++l) {
        hector->level(l).cells().ForEachCell([&values](const Eigen::Vector2i&, const OccupancyCell& cell) {
          values.push_back(cell.log_odds);
        });
      }
    }
  }
  return values;
}

class LocaliserTest : public ::testing::TestWithParam<FrontEndKind> {};

TEST_P(LocaliserTest, TracksASecondLapAndNeverWritesTheMap) {
  const std::vector<float> before = CellFingerprint(Map(GetParam()));
  Localiser localiser(Map(GetParam()), LocaliserOptions{});
  localiser.set_pose(TruthInMap(0));
  std::mt19937 rng(11);
  double worst_m = 0.0;
  for (int i = 0; i < 50; ++i) {
    // Odometry that under-reports rotation by 10 %: the matches must correct it.
    const Pose2D odometry = Pose2D(0.1 * i, 0.0, 0.9 * 0.04 * i);
    const LocalisationResult result = localiser.AddScan(ScanAt(i, &rng), odometry);
    ASSERT_EQ(result.status, LocalisationStatus::kTracking) << "scan " << i;
    EXPECT_GT(result.score, LocaliserOptions{}.min_score);
    worst_m = std::max(worst_m, (result.T_global_base.translation() - TruthInMap(i).translation()).norm());
  }
  EXPECT_LT(worst_m, 0.05);
  EXPECT_EQ(localiser.stats().tracked, 50u);
  EXPECT_EQ(localiser.stats().lost_episodes, 0u);
  EXPECT_EQ(CellFingerprint(localiser.map()), before);
  EXPECT_EQ(CellFingerprint(Map(GetParam())), before);
}

TEST_P(LocaliserTest, KidnappedRobotIsLostAndRecovers) {
  Localiser localiser(Map(GetParam()), LocaliserOptions{});
  localiser.set_pose(TruthInMap(0));
  std::mt19937 rng(12);
  for (int i = 0; i < 10; ++i) localiser.AddScan(ScanAt(i, &rng), TruthInMap(i));
  ASSERT_EQ(localiser.status(), LocalisationStatus::kTracking);
  // Carried 3.4 m round the circle (100° on); the wheels did not turn.
  int lost_at = -1, recovered_at = -1;
  for (int k = 0; k < 20 && recovered_at < 0; ++k) {
    const LocalisationResult result = localiser.AddScan(ScanAt(35 + k, &rng), TruthInMap(9));
    if (result.status == LocalisationStatus::kLost && lost_at < 0) lost_at = k;
    if (lost_at >= 0 && result.status == LocalisationStatus::kTracking) {
      recovered_at = k;
      EXPECT_LT((result.T_global_base.translation() - TruthInMap(35 + k).translation()).norm(), 0.1);
    }
  }
  EXPECT_GE(lost_at, 0);
  EXPECT_GE(recovered_at, 0);
  EXPECT_LE(recovered_at, 10);
  EXPECT_EQ(localiser.stats().lost_episodes, 1u);
  EXPECT_GE(localiser.stats().relocalisations, 1u);
}

TEST_P(LocaliserTest, FindsItselfWithoutAnInitialPose) {
  Localiser localiser(Map(GetParam()), LocaliserOptions{});
  std::mt19937 rng(13);
  int found_at = -1;
  for (int k = 0; k < 10 && found_at < 0; ++k) {
    const LocalisationResult result = localiser.AddScan(ScanAt(20 + k, &rng), std::nullopt);
    if (result.status == LocalisationStatus::kTracking) {
      found_at = k;
      EXPECT_GE(k, LocaliserOptions{}.confirm_scans);  // proposed, then confirmed by the following scans
      EXPECT_LT((result.T_global_base.translation() - TruthInMap(20 + k).translation()).norm(), 0.1);
    } else {
      EXPECT_EQ(result.status, LocalisationStatus::kUninitialised);
    }
  }
  EXPECT_GE(found_at, 0);
}

TEST_P(LocaliserTest, ForgetSearchesTheWholeMapAgain) {
  Localiser localiser(Map(GetParam()), LocaliserOptions{});
  localiser.set_pose(TruthInMap(0));
  std::mt19937 rng(17);
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(localiser.AddScan(ScanAt(i, &rng), TruthInMap(i)).status, LocalisationStatus::kTracking);
  }
  localiser.Forget();  // an operator's "relocalise"
  EXPECT_EQ(localiser.status(), LocalisationStatus::kUninitialised);
  const std::size_t searches = localiser.stats().relocalisation_searches;
  int found_at = -1;
  for (int k = 0; k < 10 && found_at < 0; ++k) {
    // Without odometry, from a place 20 scans on: only a search can find it.
    const LocalisationResult result = localiser.AddScan(ScanAt(25 + k, &rng), std::nullopt);
    if (result.status == LocalisationStatus::kTracking) {
      found_at = k;
      EXPECT_LT((result.T_global_base.translation() - TruthInMap(25 + k).translation()).norm(), 0.1);
    } else {
      EXPECT_EQ(result.status, LocalisationStatus::kUninitialised);
    }
  }
  EXPECT_GE(found_at, 0);
  EXPECT_GT(localiser.stats().relocalisation_searches, searches);
}

INSTANTIATE_TEST_SUITE_P(BothFrontEnds, LocaliserTest,
                         ::testing::Values(FrontEndKind::kWsdfLm, FrontEndKind::kHectorGn));

TEST(LocaliserOptionsTest, Validate) {
  EXPECT_EQ(LocaliserOptions{}.Validate(), "");
  LocaliserOptions options;
  options.min_score = 1.5;
  EXPECT_NE(options.Validate(), "");
  options = LocaliserOptions{};
  options.lost_after_scans = 0;
  EXPECT_NE(options.Validate(), "");
}

/// A source that proposes nothing: a lost robot stays lost (the candidate source is the only way back).
class NoCandidates final : public RelocalisationCandidateSource {
 public:
  explicit NoCandidates(int* calls) : calls_(calls) {}
  std::vector<RelocalisationCandidate> Candidates(const SlamState&, std::span<const Eigen::Vector2d>,
                                                  const std::optional<Pose2D>&) override {
    ++*calls_;
    return {};
  }

 private:
  int* calls_;
};

TEST(LocaliserCandidates, RelocalisationAsksTheGivenSource) {
  int calls = 0;
  Localiser localiser(Map(FrontEndKind::kWsdfLm), LocaliserOptions{}, std::make_unique<NoCandidates>(&calls));
  std::mt19937 rng(14);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(localiser.AddScan(ScanAt(k, &rng), std::nullopt).status, LocalisationStatus::kUninitialised);
  }
  EXPECT_EQ(calls, 4);
}

}  // namespace
}  // namespace wsdf
