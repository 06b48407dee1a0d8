#pragma once

#include <cmath>
#include <vector>

namespace wsdf {

/// The maps of a coarse-to-fine pyramid, finest first: level l has the options of the finest level with
/// `resolution_m` scaled by 2^l (5, 10, 20 cm for a 5 cm base and 3 levels, as in Hector SLAM).
/// `MapOptions` needs a `resolution_m` member; `Map` is constructible from it.
template <typename Map, typename MapOptions>
std::vector<Map> MakeMapPyramid(const MapOptions& finest, int levels) {
  std::vector<Map> maps;
  maps.reserve(static_cast<std::size_t>(levels));
  for (int l = 0; l < levels; ++l) {
    MapOptions level = finest;
    level.resolution_m = finest.resolution_m * std::ldexp(1.0, l);
    maps.emplace_back(level);
  }
  return maps;
}

}  // namespace wsdf
