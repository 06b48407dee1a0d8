#pragma once
// The map of the bag-of-words localisation tests: four distinct rooms, one frozen submap each (grid frame =
// world frame), and a vocabulary trained on those submaps (a closed world).

#include <memory>
#include <vector>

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
    RoomSubmaps rooms = BuildRoomSubmaps(DistinctRooms(kRooms, kSpacingM), kRooms, kSpacingM);
    TestMap m;
    for (std::shared_ptr<const Submap>& submap : rooms.submaps) {
      SlamStateSubmap saved;
      saved.T_global_submap = submap->T_local_submap();  // so that T_global_grid() is the identity
      saved.submap = std::move(submap);
      m.state.submaps.push_back(std::move(saved));
    }
    m.vocabulary = std::move(rooms.vocabulary);
    return m;
  }();
  return map;
}

}  // namespace wsdf::testing
