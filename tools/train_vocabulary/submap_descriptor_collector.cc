#include "tools/train_vocabulary/submap_descriptor_collector.h"

#include "core/matching/probability_grid.h"

namespace wsdf {

std::vector<std::shared_ptr<const Submap>> FinishedSubmapsOfLog(const carmen::CarmenLog& log,
                                                                const FrontEndOptions& options) {
  FrontEnd front_end(options);
  std::vector<std::shared_ptr<const Submap>> submaps;
  for (const carmen::CarmenScan& scan : log.scans) {
    const std::optional<FrontEndResult> result = front_end.AddScan(scan.scan, scan.odometry_pose);
    if (result.has_value() && result->submap_insertion.finished != nullptr)
      submaps.push_back(result->submap_insertion.finished);
  }
  return submaps;
}

std::vector<std::vector<OrbDescriptor>> SubmapDescriptors(
    const std::vector<std::shared_ptr<const Submap>>& submaps, const SubmapFeatureOptions& options) {
  const SubmapFeatureExtractor extractor(options);
  std::vector<std::vector<OrbDescriptor>> documents;
  for (const auto& submap : submaps)
    documents.push_back(extractor.Extract(ProbabilityGrid::FromOccupancyGrid(submap->grid())).descriptors);
  return documents;
}

}  // namespace wsdf
