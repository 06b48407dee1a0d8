#include "daemon/state/slam_state_codec.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "slam_state.pb.h"
#include "tests/core/slam/synthetic_slam_state.h"

namespace wsdf {
namespace {

/// The synthetic state with made-up descriptions of its submaps (the codec does not interpret them).
SlamState DescribedState(FrontEndKind kind) {
  SlamState state = testing::MakeSyntheticSlamState(kind);
  state.vocabulary_id = "wsdfvoc-k2-d1-w2-crc32-00000000";
  state.features_id = "orb-v1 test";
  for (std::size_t s = 0; s < state.submaps.size(); ++s) {
    SlamStateSubmapDescription& description = state.submaps[s].description;
    for (int k = 0; k < 5; ++k) {
      description.keypoints_m.emplace_back(0.1 * k + 0.01 * static_cast<double>(s), -0.3 * k);
      std::array<std::uint8_t, 32> descriptor{};
      for (std::size_t b = 0; b < descriptor.size(); ++b)
        descriptor[b] = static_cast<std::uint8_t>(37 * static_cast<std::size_t>(k) + 11 * b + s);
      description.descriptors.push_back(descriptor);
    }
    description.bow = {{3, 0.25}, {17, 0.5 / 3.0}, {40, 1.0 - 0.25 - 0.5 / 3.0}};
  }
  return state;
}

const std::string& EncodedState(FrontEndKind kind) {
  static const std::string wsdf = EncodeSlamState(DescribedState(FrontEndKind::kWsdfLm));
  static const std::string hector = EncodeSlamState(DescribedState(FrontEndKind::kHectorGn));
  return kind == FrontEndKind::kWsdfLm ? wsdf : hector;
}

/// A state the failed loads must leave alone.
SlamState Sentinel() {
  SlamState state;
  state.vocabulary_id = "untouched";
  return state;
}

std::string DecodeError(std::string_view bytes) {
  SlamState state = Sentinel();
  std::string error;
  EXPECT_FALSE(DecodeSlamState(bytes, FrontEndOptions{}, &state, &error));
  EXPECT_EQ(state.vocabulary_id, "untouched");
  EXPECT_TRUE(state.submaps.empty());
  return error;
}

class SlamStateCodec : public ::testing::TestWithParam<FrontEndKind> {};

TEST_P(SlamStateCodec, LoadThenSaveGivesTheSameBytes) {
  const std::string& bytes = EncodedState(GetParam());
  SlamState loaded;
  std::string error;
  ASSERT_TRUE(DecodeSlamState(bytes, FrontEndOptions{}, &loaded, &error)) << error;
  EXPECT_EQ(EncodeSlamState(loaded), bytes);
}

TEST_P(SlamStateCodec, LoadedStateHasTheMapAndTheGraph) {
  const SlamState original = DescribedState(GetParam());
  SlamState loaded;
  std::string error;
  ASSERT_TRUE(DecodeSlamState(EncodeSlamState(original), FrontEndOptions{}, &loaded, &error)) << error;
  EXPECT_EQ(loaded.front_end.kind, GetParam());
  EXPECT_EQ(MapShapeDifference(loaded.front_end, original.front_end), "");
  ASSERT_EQ(loaded.submaps.size(), original.submaps.size());
  ASSERT_GE(loaded.submaps.size(), 4u);
  for (std::size_t i = 0; i < loaded.submaps.size(); ++i) {
    EXPECT_TRUE(loaded.submaps[i].submap->finished());
    EXPECT_EQ(loaded.submaps[i].submap->num_scans(), original.submaps[i].submap->num_scans());
    EXPECT_EQ(loaded.submaps[i].T_global_submap.x(), original.submaps[i].T_global_submap.x());
    EXPECT_EQ(loaded.submaps[i].submap->grid().Probability(Eigen::Vector2i(10, 3)),
              original.submaps[i].submap->grid().Probability(Eigen::Vector2i(10, 3)));
  }
  // The submaps' descriptions for relocalisation, exactly.
  EXPECT_EQ(loaded.vocabulary_id, original.vocabulary_id);
  EXPECT_EQ(loaded.features_id, original.features_id);
  for (std::size_t i = 0; i < loaded.submaps.size(); ++i) {
    const SlamStateSubmapDescription& a = original.submaps[i].description;
    const SlamStateSubmapDescription& b = loaded.submaps[i].description;
    EXPECT_EQ(b.keypoints_m, a.keypoints_m);
    EXPECT_EQ(b.descriptors, a.descriptors);
    ASSERT_EQ(b.bow.size(), a.bow.size());
    for (std::size_t w = 0; w < a.bow.size(); ++w) {
      EXPECT_EQ(b.bow[w].word_id, a.bow[w].word_id);
      EXPECT_EQ(b.bow[w].weight, a.bow[w].weight);
    }
  }
  ASSERT_EQ(loaded.nodes.size(), original.nodes.size());
  EXPECT_EQ(loaded.nodes.back().stamp, original.nodes.back().stamp);
  EXPECT_EQ(loaded.nodes.back().T_global_base.yaw(), original.nodes.back().T_global_base.yaw());
  ASSERT_EQ(loaded.constraints.size(), original.constraints.size());
  EXPECT_EQ(loaded.constraints.back().kind, original.constraints.back().kind);
  EXPECT_EQ(loaded.constraints.back().sqrt_information, original.constraints.back().sqrt_information);
  // The front-end matches a scan against a loaded submap exactly as against the original.
  const Pose2D guess(0.05, -0.03, 0.02);
  const auto world = testing::SyntheticWorld::Room();
  const FilteredScan scan =
      FilterScan(world.Scan(testing::SyntheticLapPose(5)), original.front_end.scan_filter);
  const Submap& a = *original.submaps[0].submap;
  const Submap& b = *loaded.submaps[0].submap;
  const Pose2D initial_T_grid_sensor = a.T_local_submap() * guess;
  EXPECT_EQ(a.matcher().Match(scan.points_sensor, initial_T_grid_sensor).T_map_sensor.x(),
            b.matcher().Match(scan.points_sensor, initial_T_grid_sensor).T_map_sensor.x());
}

INSTANTIATE_TEST_SUITE_P(BothFrontEnds, SlamStateCodec,
                         ::testing::Values(FrontEndKind::kWsdfLm, FrontEndKind::kHectorGn));

TEST(SlamStateCodecErrors, TruncatedFileIsRefused) {
  const std::string& bytes = EncodedState(FrontEndKind::kWsdfLm);
  EXPECT_EQ(DecodeError(bytes.substr(0, bytes.size() - 1)).rfind("truncated: the header announces", 0), 0u);
  EXPECT_EQ(DecodeError(bytes.substr(0, bytes.size() / 2)).rfind("truncated", 0), 0u);
  EXPECT_EQ(DecodeError(bytes.substr(0, 11)).rfind("truncated: 11 bytes", 0), 0u);
  EXPECT_EQ(DecodeError("").rfind("truncated", 0), 0u);
}

TEST(SlamStateCodecErrors, FlippedBitIsRefused) {
  const std::string& bytes = EncodedState(FrontEndKind::kWsdfLm);
  for (const std::size_t at : {std::size_t{25}, bytes.size() / 2, bytes.size() - 6, bytes.size() - 1}) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    EXPECT_EQ(DecodeError(flipped).rfind("checksum mismatch", 0), 0u) << "byte " << at;
  }
}

TEST(SlamStateCodecErrors, OtherVersionIsRefused) {
  std::string bytes = EncodedState(FrontEndKind::kWsdfLm);
  bytes[8] = 2;
  EXPECT_EQ(DecodeError(bytes), "unsupported format version 2 (this build reads version 1)");
}

TEST(SlamStateCodecErrors, OtherFileIsRefused) {
  std::string bytes = EncodedState(FrontEndKind::kWsdfLm);
  bytes[0] = 'P';
  EXPECT_EQ(DecodeError(bytes).rfind("not a wsdf-slam state file", 0), 0u);
  EXPECT_EQ(DecodeError(bytes + "trailing").rfind("not a wsdf-slam state file", 0), 0u);
}

TEST(SlamStateCodecErrors, TrailingBytesAreRefused) {
  EXPECT_EQ(DecodeError(EncodedState(FrontEndKind::kWsdfLm) + "x").rfind("malformed payload", 0), 0u);
}

TEST(SlamStateCodecErrors, GarbagePayloadIsRefused) {
  SlamState state = Sentinel();
  std::string error;
  EXPECT_FALSE(DecodeSlamStatePayload("\xff\xff\xff\xff", FrontEndOptions{}, &state, &error));
  EXPECT_EQ(error.rfind("malformed payload", 0), 0u);
  EXPECT_EQ(state.vocabulary_id, "untouched");
}

TEST(SlamStateCodecErrors, InconsistentStateIsRefused) {
  const std::string& bytes = EncodedState(FrontEndKind::kWsdfLm);
  state::SlamState message;
  ASSERT_TRUE(message.ParseFromString(bytes.substr(20, bytes.size() - 24)));
  const auto refused = [](const state::SlamState& tampered) {
    SlamState state = Sentinel();
    std::string error;
    EXPECT_FALSE(DecodeSlamStatePayload(tampered.SerializeAsString(), FrontEndOptions{}, &state, &error));
    EXPECT_EQ(state.vocabulary_id, "untouched");
    return error;
  };
  state::SlamState tampered = message;
  tampered.mutable_submaps(1)->set_id(7);
  EXPECT_EQ(refused(tampered), "invalid state: submap ids are not 0, 1, 2, ...");
  tampered = message;
  tampered.mutable_submaps(0)->mutable_grid()->set_x(0, 1 << 24);
  EXPECT_EQ(refused(tampered), "invalid state: occupancy layer: cell index out of range");
  tampered = message;
  tampered.mutable_submaps(0)->mutable_wsdf_levels(0)->add_weight(1.0f);
  EXPECT_EQ(refused(tampered), "invalid state: wsdf layer: value arrays of different lengths");
  tampered = message;
  tampered.mutable_constraints(0)->set_to_scan(100000);
  EXPECT_EQ(refused(tampered), "invalid state: constraint to an unknown node");
  tampered = message;
  tampered.mutable_map_options()->set_front_end_kind("icp");
  EXPECT_EQ(refused(tampered), "invalid state: unknown front-end kind 'icp'");
  tampered = message;
  tampered.mutable_map_options()->set_wsdf_resolution_m(0.0);
  EXPECT_EQ(refused(tampered), "invalid state: wsdf resolution out of range");
  tampered = message;
  tampered.mutable_submaps(2)->mutable_features()->mutable_descriptors()->pop_back();
  EXPECT_EQ(refused(tampered),
            "invalid state: submap features: keypoint and descriptor arrays of different lengths");
  tampered = message;
  tampered.mutable_submaps(2)->mutable_features()->set_y_m(1, std::nan(""));
  EXPECT_EQ(refused(tampered), "invalid state: submap keypoint is not finite");
  tampered = message;
  tampered.mutable_submaps(2)->mutable_bow()->set_word_id(1, 3);
  EXPECT_EQ(refused(tampered), "invalid state: bag-of-words word ids not increasing");
  tampered = message;
  tampered.mutable_submaps(2)->mutable_bow()->set_weight(0, -0.5);
  EXPECT_EQ(refused(tampered), "invalid state: bag-of-words weight is negative or not finite");
  tampered = message;
  tampered.mutable_submaps(2)->mutable_bow()->add_word_id(50);
  EXPECT_EQ(refused(tampered), "invalid state: bag-of-words arrays of different lengths");
}

TEST(SlamStateCodec, LoadedMapShapeOverridesTheConfiguredOne) {
  FrontEndOptions configured;
  configured.kind = FrontEndKind::kHectorGn;
  configured.wsdf_lm.map.resolution_m = 0.1;
  configured.max_correction_m = 0.7;  // not map-shaping: kept
  SlamState loaded;
  std::string error;
  ASSERT_TRUE(DecodeSlamState(EncodedState(FrontEndKind::kWsdfLm), configured, &loaded, &error)) << error;
  EXPECT_EQ(loaded.front_end.kind, FrontEndKind::kWsdfLm);
  EXPECT_EQ(loaded.front_end.wsdf_lm.map.resolution_m, 0.05);
  EXPECT_EQ(loaded.front_end.max_correction_m, 0.7);
  EXPECT_EQ(MapShapeDifference(configured, loaded.front_end), "front_end.kind: hector-gn vs wsdf-lm");
  configured.kind = FrontEndKind::kWsdfLm;
  EXPECT_EQ(MapShapeDifference(configured, loaded.front_end),
            "front_end.wsdf_lm.map.resolution_m: 0.10000000000000001 vs 0.050000000000000003");
}

TEST(SlamStateCodec, SubmapPathOptionsRoundTripAndAnOlderFileKeepsTheConfiguredOnes) {
  SlamState original = DescribedState(FrontEndKind::kWsdfLm);
  SubmapOptions& submaps = original.front_end.submaps;
  submaps.min_path_length_m = 5.0;
  submaps.max_scans_per_submap = 300;
  submaps.max_path_length_m = 40.0;
  submaps.min_scans_per_submap = 12;
  const std::string bytes = EncodeSlamState(original);
  SlamState loaded;
  std::string error;
  ASSERT_TRUE(DecodeSlamState(bytes, FrontEndOptions{}, &loaded, &error)) << error;
  EXPECT_EQ(MapShapeDifference(loaded.front_end, original.front_end), "");
  EXPECT_EQ(loaded.front_end.submaps.max_path_length_m, 40.0);
  EXPECT_EQ(loaded.front_end.submaps.min_scans_per_submap, 12);
  // A file written before these fields existed: the configured values stay.
  state::SlamState message;
  ASSERT_TRUE(message.ParseFromString(bytes.substr(20, bytes.size() - 24)));
  state::MapOptions* map_options = message.mutable_map_options();
  map_options->clear_submap_min_path_length_m();
  map_options->clear_max_scans_per_submap();
  map_options->clear_submap_max_path_length_m();
  map_options->clear_min_scans_per_submap();
  FrontEndOptions configured;
  configured.submaps.max_path_length_m = 25.0;
  configured.submaps.min_scans_per_submap = 7;
  SlamState older;
  ASSERT_TRUE(DecodeSlamStatePayload(message.SerializeAsString(), configured, &older, &error)) << error;
  EXPECT_EQ(older.front_end.submaps.max_path_length_m, 25.0);
  EXPECT_EQ(older.front_end.submaps.min_scans_per_submap, 7);
  EXPECT_EQ(older.front_end.submaps.min_path_length_m, configured.submaps.min_path_length_m);
  EXPECT_EQ(older.front_end.submaps.scans_per_submap, original.front_end.submaps.scans_per_submap);
  // A saved value the options refuse is refused, not loaded.
  map_options->set_min_scans_per_submap(1);
  EXPECT_FALSE(DecodeSlamStatePayload(message.SerializeAsString(), configured, &older, &error));
  EXPECT_NE(error.find("min_scans_per_submap"), std::string::npos) << error;
}

}  // namespace
}  // namespace wsdf
