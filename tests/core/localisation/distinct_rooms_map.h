#pragma once
// The map of the bag-of-words localisation tests: four distinct rooms, one frozen submap each (grid frame =
// world frame), and a vocabulary trained on those submaps (a closed world).

#include <memory>
#include <vector>

#include "core/relocalisation/submap_feature_extractor.h"
#include "core/relocalisation/vocabulary.h"
#include "core/slam/slam_state.h"
#include "tests/core/relocalisation/relocalisation_test_world.h"

namespace wsdf::testing {

inline constexpr double kSpacingM = 40.0;
inline constexpr int kRooms = 4;

struct TestMap {
  SlamState state;
  std::shared_ptr<const Vocabulary> vocabulary;
};

inline const TestMap& DistinctRoomsMap() {
  static const TestMap map = [] {
    TestMap m;
    const SyntheticWorld world = DistinctRooms(kRooms, kSpacingM);
    std::vector<std::vector<OrbDescriptor>> documents;
    const SubmapFeatureExtractor extractor{SubmapFeatureOptions{}};
    for (int r = 0; r < kRooms; ++r) {
      auto submap =
          SubmapFromScans(world, r, PosesInRoom(Eigen::Vector2d(r * kSpacingM + 4.0, 3.0), 8, 0.1 * r));
      documents.push_back(extractor.Extract(ProbabilityGrid::FromOccupancyGrid(submap->grid())).descriptors);
      SlamStateSubmap saved;
      saved.T_global_submap = submap->T_local_submap();  // so that T_global_grid() is the identity
      saved.submap = std::move(submap);
      m.state.submaps.push_back(std::move(saved));
    }
    VocabularyOptions options;
    options.branching = 8;
    options.depth = 3;
    m.vocabulary = std::make_shared<Vocabulary>(Vocabulary::Train(documents, options));
    return m;
  }();
  return map;
}

}  // namespace wsdf::testing
