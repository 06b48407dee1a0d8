#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.h"

namespace wsdf {

struct RelocalisationConsistencyOptions {
  /// Consecutive accepted relocalisations that must agree before one is trusted.
  int required_agreements = 3;
  /// Agreement: their corrections T_global_local (relocalised pose × the front-end's local pose⁻¹) differ
  /// by at most this much.
  double max_translation_m = 0.3;
  double max_rotation_rad = 0.05235987755982988;  // 3°

  std::string Validate() const;
};

/// Accepts a relocalisation only when N consecutive queries agree (the first of the two checks the issue
/// offers). Each accepted relocalisation of the robot at T_global_base while the running front-end reports
/// T_local_base proposes a correction T_global_local; a correction is confirmed when the last
/// `required_agreements` proposals all lie within the tolerance of the newest. Any ambiguous or rejected
/// query, or a proposal that disagrees, restarts the count. Pure computation; not thread-safe.
class RelocalisationConsistencyCheck {
 public:
  explicit RelocalisationConsistencyCheck(const RelocalisationConsistencyOptions& options);

  /// An accepted relocalisation. Returns the confirmed correction T_global_local once enough agree.
  std::optional<Pose2D> AddAccepted(const Pose2D& T_global_base, const Pose2D& T_local_base);
  /// A query that was ambiguous or found nothing: the agreement count restarts.
  void AddRejected() { proposals_.clear(); }

  std::size_t agreeing() const { return proposals_.size(); }

 private:
  bool Agree(const Pose2D& a, const Pose2D& b) const;

  RelocalisationConsistencyOptions options_;
  std::vector<Pose2D> proposals_;  // consecutive agreeing corrections, oldest first
};

}  // namespace wsdf
