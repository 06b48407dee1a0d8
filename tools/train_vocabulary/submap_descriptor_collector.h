#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "core/front_end/front_end.h"
#include "core/relocalisation/orb_descriptor.h"
#include "core/relocalisation/submap_feature_extractor.h"
#include "core/submaps/submap.h"
#include "drivers/carmen/carmen_log_reader.h"

namespace wsdf {

/// Runs a front-end with submaps over a CARMEN log and returns every finished submap (in order). Offline and
/// deterministic; no back-end is needed for a submap's contents.
std::vector<std::shared_ptr<const Submap>> FinishedSubmapsOfLog(const carmen::CarmenLog& log,
                                                                const FrontEndOptions& options);

/// The ORB descriptors of each submap (one training document per submap).
std::vector<std::vector<OrbDescriptor>> SubmapDescriptors(
    const std::vector<std::shared_ptr<const Submap>>& submaps, const SubmapFeatureOptions& options);

}  // namespace wsdf
