#include "core/localisation/saved_submap_appearance.h"

#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/localisation/bow_relocalisation_candidate_source.h"
#include "tests/core/localisation/distinct_rooms_map.h"

namespace wsdf {
namespace {

Relocaliser MakeRelocaliser(
    std::shared_ptr<const Vocabulary> vocabulary = testing::DistinctRoomsMap().vocabulary,
    const SubmapFeatureOptions& features = SubmapFeatureOptions{}) {
  RelocaliserOptions options;
  options.features = features;
  return Relocaliser(std::move(vocabulary), options);
}

SlamState DescribedMap() {
  SlamState state = testing::DistinctRoomsMap().state;
  DescribeSubmaps(MakeRelocaliser(), &state);
  return state;
}

TEST(SavedSubmapAppearance, DescribesEverySubmapOnceAndNamesTheVocabularyAndTheFeatures) {
  const Relocaliser relocaliser = MakeRelocaliser();
  SlamState state = testing::DistinctRoomsMap().state;
  EXPECT_EQ(DescribeSubmaps(relocaliser, &state), state.submaps.size());
  EXPECT_EQ(state.vocabulary_id, relocaliser.vocabulary_id());
  EXPECT_EQ(state.features_id, relocaliser.features_id());
  EXPECT_EQ(state.vocabulary_id.rfind("wsdfvoc-k8-d3-w", 0), 0u) << state.vocabulary_id;
  EXPECT_NE(state.features_id.find("max_features=800"), std::string::npos) << state.features_id;
  for (const SlamStateSubmap& submap : state.submaps) {
    const SubmapAppearance fresh = relocaliser.Describe(*submap.submap);
    ASSERT_FALSE(fresh.features.descriptors.empty());
    EXPECT_EQ(submap.description.keypoints_m, fresh.features.keypoints_m);
    EXPECT_EQ(submap.description.descriptors, fresh.features.descriptors);
    ASSERT_EQ(submap.description.bow.size(), fresh.bow.entries.size());
  }
  EXPECT_EQ(DescribeSubmaps(relocaliser, &state), 0u);  // already described with these ids
  // Other feature options: every submap is described again.
  SubmapFeatureOptions other;
  other.max_features = 200;
  EXPECT_EQ(DescribeSubmaps(MakeRelocaliser(testing::DistinctRoomsMap().vocabulary, other), &state),
            state.submaps.size());
  EXPECT_NE(state.features_id, relocaliser.features_id());
}

TEST(SavedSubmapAppearance, TheSavedAppearanceIsWhatDescribeGives) {
  const SlamState state = DescribedMap();
  const Relocaliser relocaliser = MakeRelocaliser();
  for (std::size_t i = 0; i < state.submaps.size(); ++i) {
    std::string why;
    const std::optional<SubmapAppearance> saved = SavedAppearance(relocaliser, state, i, &why);
    ASSERT_TRUE(saved.has_value()) << why;
    const SubmapAppearance fresh = relocaliser.Describe(*state.submaps[i].submap);
    EXPECT_EQ(saved->features.keypoints_m, fresh.features.keypoints_m);
    EXPECT_EQ(saved->features.descriptors, fresh.features.descriptors);
    ASSERT_EQ(saved->bow.entries.size(), fresh.bow.entries.size());
    for (std::size_t w = 0; w < fresh.bow.entries.size(); ++w) {
      EXPECT_EQ(saved->bow.entries[w].word, fresh.bow.entries[w].word);
      EXPECT_EQ(saved->bow.entries[w].weight, fresh.bow.entries[w].weight);
    }
  }
}

TEST(SavedSubmapAppearance, ADescriptionThatDoesNotFitIsRefusedWithTheReason) {
  const SlamState described = DescribedMap();
  const Relocaliser relocaliser = MakeRelocaliser();
  const auto why = [&relocaliser](const SlamState& state) {
    std::string reason;
    EXPECT_FALSE(SavedAppearance(relocaliser, state, 1, &reason).has_value());
    return reason;
  };
  EXPECT_EQ(why(testing::DistinctRoomsMap().state), "the map was saved without descriptions");
  // Another vocabulary (trained with another seed) or other feature options.
  VocabularyOptions options;
  options.branching = 8;
  options.depth = 3;
  options.seed = 99;
  std::vector<std::vector<OrbDescriptor>> documents;
  for (const SlamStateSubmap& submap : described.submaps) documents.push_back(submap.description.descriptors);
  const Relocaliser other_vocabulary =
      MakeRelocaliser(std::make_shared<Vocabulary>(Vocabulary::Train(documents, options)));
  ASSERT_NE(other_vocabulary.vocabulary_id(), relocaliser.vocabulary_id());
  std::string reason;
  EXPECT_FALSE(SavedAppearance(other_vocabulary, described, 1, &reason).has_value());
  EXPECT_EQ(reason.rfind("described with vocabulary " + relocaliser.vocabulary_id(), 0), 0u) << reason;
  SubmapFeatureOptions features;
  features.blur_sigma_px = 0.5;
  EXPECT_FALSE(SavedAppearance(MakeRelocaliser(testing::DistinctRoomsMap().vocabulary, features), described,
                               1, &reason)
                   .has_value());
  EXPECT_EQ(reason.rfind("described with features", 0), 0u) << reason;
  // Descriptions that do not fit the vocabulary.
  SlamState state = described;
  state.submaps[1].description.bow.back().word_id =
      static_cast<std::uint32_t>(relocaliser.vocabulary().num_words());
  EXPECT_EQ(why(state),
            "submap 1: a bag-of-words word outside the vocabulary, out of order or with a bad weight");
  state = described;
  state.submaps[1].description.bow.front().weight += 0.1;
  EXPECT_EQ(why(state), "submap 1: bag-of-words weights do not sum to 1");
  state = described;
  state.submaps[1].description.descriptors.pop_back();
  EXPECT_EQ(why(state), "submap 1: keypoints and descriptors differ in number");
  state = described;
  state.submaps[1].description = {};
  EXPECT_EQ(why(state), "submap 1: not described");
}

TEST(SavedSubmapAppearance, TheCandidateSourceUsesTheSavedDescriptionsAndFindsTheSamePlace) {
  const SlamState described = DescribedMap();
  BowRelocalisationCandidateSource saved(described, testing::DistinctRoomsMap().vocabulary,
                                         BowRelocalisationOptions{});
  BowRelocalisationCandidateSource fresh(testing::DistinctRoomsMap().state,
                                         testing::DistinctRoomsMap().vocabulary, BowRelocalisationOptions{});
  EXPECT_EQ(saved.submaps_from_map(), described.submaps.size());
  EXPECT_EQ(saved.why_described(), "");
  EXPECT_EQ(fresh.submaps_from_map(), 0u);
  EXPECT_EQ(fresh.why_described(), "the map was saved without descriptions");
  const testing::SyntheticWorld world = testing::DistinctRooms(testing::kRooms, testing::kSpacingM);
  for (int i = 0; i < 8; ++i) {
    LaserScan scan =
        world.Scan(Pose2D(2 * testing::kSpacingM + 3.0, 2.5, 1.2) * Pose2D(0.06 * i, 0.0, 0.02 * i));
    scan.stamp = SensorTimeFromSeconds(10.0 + 0.2 * i);
    saved.Observe(scan, std::nullopt);
    fresh.Observe(scan, std::nullopt);
  }
  const auto a = saved.Candidates(described, {}, std::nullopt);
  const auto b = fresh.Candidates(testing::DistinctRoomsMap().state, {}, std::nullopt);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].submap_index, 2u);
  EXPECT_EQ(a[0].submap_index, b[0].submap_index);
  EXPECT_EQ(a[0].T_global_base_guess->x(), b[0].T_global_base_guess->x());
  EXPECT_EQ(a[0].T_global_base_guess->yaw(), b[0].T_global_base_guess->yaw());
  EXPECT_EQ(saved.last_result().score, fresh.last_result().score);
}

}  // namespace
}  // namespace wsdf
