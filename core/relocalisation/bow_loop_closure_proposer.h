#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "core/common/pose2d.h"
#include "core/relocalisation/relocaliser.h"
#include "core/relocalisation/vocabulary.h"
#include "core/slam/loop_closure_proposer.h"
#include "core/submaps/submap.h"

namespace wsdf {

/// Loop-closure proposals by appearance for the SLAM back-end (paper §3.3: "the same lookup also proposes
/// loop-closure candidates"): a Relocaliser over the finished submaps, queried with each newly finished
/// submap's own image (bag of words, RANSAC between the two submaps' features, branch and bound in a small
/// window, the ambiguity rule). A query's description is kept and reused when that submap is added, so each
/// submap is described once. Pure computation; not thread-safe (the back-end calls it from one thread).
class BowLoopClosureProposer final : public LoopClosureProposer {
 public:
  /// The relocaliser's options for proposals: 16 bag-of-words candidates, no whole-submap fallback (the
  /// back-end's own search covers the submaps near its estimate).
  static RelocaliserOptions DefaultOptions();

  BowLoopClosureProposer(std::shared_ptr<const Vocabulary> vocabulary, const RelocaliserOptions& options);

  void AddSubmap(std::shared_ptr<const Submap> submap, const Pose2D& T_global_grid) override;
  void SetSubmapPose(int submap_id, const Pose2D& T_global_grid) override;
  std::optional<LoopClosureProposal> Propose(std::shared_ptr<const Submap> query, const Pose2D& T_grid_sensor,
                                             std::span<const Eigen::Vector2d> points_sensor) override;

  std::size_t queries() const { return queries_; }
  std::size_t accepted() const { return accepted_; }
  std::size_t ambiguous() const { return ambiguous_; }

 private:
  Relocaliser relocaliser_;
  std::map<int, SubmapAppearance> described_;  // queries' descriptions, by submap id, until added
  std::size_t queries_ = 0;
  std::size_t accepted_ = 0;
  std::size_t ambiguous_ = 0;
};

}  // namespace wsdf
