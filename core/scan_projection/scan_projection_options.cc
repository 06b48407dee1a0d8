#include "core/scan_projection/scan_projection_options.h"

#include <cmath>

namespace wsdf {

std::optional<ProjectionMode> ParseProjectionMode(std::string_view name) {
  if (name == "ring_selection") return ProjectionMode::kRingSelection;
  if (name == "height_band") return ProjectionMode::kHeightBand;
  return std::nullopt;
}

std::string ScanProjectionOptions::Validate() const {
  if (mode == ProjectionMode::kRingSelection) {
    if (rings.empty()) return "rings must not be empty in ring selection mode";
    for (const std::uint16_t ring : rings) {
      if (ring >= 64) return "rings must be < 64";
    }
  }
  if (!(std::isfinite(z_min_m) && std::isfinite(z_max_m) && z_min_m < z_max_m)) {
    return "z_min_m must be < z_max_m (both finite)";
  }
  if (beams < 4 || beams > 36000) return "beams must be in [4, 36000]";
  if (!(min_range_m >= 0.0 && std::isfinite(max_range_m) && min_range_m < max_range_m)) {
    return "need 0 <= min_range_m < max_range_m (finite)";
  }
  if (std::string error = mount.Validate(); !error.empty()) return error;
  return deskew.Validate();
}

}  // namespace wsdf
