#include "core/relocalisation/relocalisation_consistency_check.h"

#include <cassert>
#include <cmath>

namespace wsdf {

std::string RelocalisationConsistencyOptions::Validate() const {
  if (required_agreements < 1) return "required_agreements must be >= 1";
  if (!(max_translation_m > 0.0) || !(max_rotation_rad > 0.0))
    return "max_translation_m and max_rotation_rad must be > 0";
  return {};
}

RelocalisationConsistencyCheck::RelocalisationConsistencyCheck(
    const RelocalisationConsistencyOptions& options)
    : options_(options) {
  assert(options_.Validate().empty());
}

bool RelocalisationConsistencyCheck::Agree(const Pose2D& a, const Pose2D& b) const {
  const Pose2D delta = a.inverse() * b;
  return delta.translation().norm() <= options_.max_translation_m &&
         std::abs(NormalizeAngle(delta.yaw())) <= options_.max_rotation_rad;
}

std::optional<Pose2D> RelocalisationConsistencyCheck::AddAccepted(const Pose2D& T_global_base,
                                                                  const Pose2D& T_local_base) {
  const Pose2D T_global_local = T_global_base * T_local_base.inverse();
  if (!proposals_.empty() && !Agree(proposals_.back(), T_global_local)) proposals_.clear();
  proposals_.push_back(T_global_local);
  if (proposals_.size() > static_cast<std::size_t>(options_.required_agreements))
    proposals_.erase(proposals_.begin());
  if (proposals_.size() < static_cast<std::size_t>(options_.required_agreements)) return std::nullopt;
  for (const Pose2D& p : proposals_)
    if (!Agree(p, T_global_local)) return std::nullopt;
  return T_global_local;
}

}  // namespace wsdf
