#include "core/slam/slam_back_end.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "core/back_end/pose_graph_2d.h"
#include "core/matching/probability_grid.h"
#include "core/matching/scan_to_map_matcher.h"
#include "core/slam/slam_state.h"

namespace wsdf {

std::string SlamBackEndOptions::Validate() const {
  if (std::string error = loop_closure.Validate(); !error.empty()) return error;
  if (std::string error = loop_closure_voxel_filter.Validate(); !error.empty()) return error;
  if (!(loop_closure_loss_scale > 0.0)) return "loop_closure_loss_scale must be > 0";
  if (max_optimizer_iterations < 1 || !(max_optimizer_time_s > 0.0)) return "optimizer budget must be > 0";
  if (!(loop_closure_search_distance_m >= 0.0)) return "loop_closure_search_distance_m must be >= 0";
  if (loop_closure_every_n_nodes < 1) return "loop_closure_every_n_nodes must be >= 1";
  if (max_candidates_per_node < 0) return "max_candidates_per_node must be >= 0";
  if (min_loop_node_separation < 1) return "min_loop_node_separation must be >= 1";
  if (!(max_refinement_correction_m > 0.0)) return "max_refinement_correction_m must be > 0";
  if (loop_closure_refinement_levels < 1) return "loop_closure_refinement_levels must be >= 1";
  if (!(tracked_loop_closure_path_m >= 0.0) || !(tracked_window_m >= 0.0) || !(tracked_window_yaw_rad >= 0.0))
    return "tracked_loop_closure_path_m, tracked_window_m and tracked_window_yaw_rad must be >= 0";
  if (!(loop_closure_max_residual_sigmas >= 0.0)) return "loop_closure_max_residual_sigmas must be >= 0";
  if (optimize_every_n_nodes < 1) return "optimize_every_n_nodes must be >= 1";
  for (const double sigma : {intra_submap_sigma_m, intra_submap_sigma_rad, loop_closure_sigma_m,
                             loop_closure_sigma_rad, odometry_sigma_m, odometry_sigma_rad}) {
    if (!(sigma > 0.0)) return "constraint sigmas must be > 0";
  }
  if (!(intra_submap_max_anisotropy >= 1.0)) return "intra_submap_max_anisotropy must be >= 1";
  if (!(odometry_sigma_per_m >= 0.0) || !(odometry_sigma_rad_per_m >= 0.0))
    return "odometry sigmas per metre must be >= 0";
  return {};
}

namespace {

PoseGraphOptions ToPoseGraphOptions(const SlamBackEndOptions& options) {
  PoseGraphOptions graph;
  graph.loop_closure_loss = options.loop_closure_loss;
  graph.loop_closure_loss_scale = options.loop_closure_loss_scale;
  graph.max_num_iterations = options.max_optimizer_iterations;
  graph.max_solver_time_in_seconds = options.max_optimizer_time_s;
  graph.num_threads = 1;
  return graph;
}

/// √information of a scan-to-submap constraint (σ_m, σ_rad) whose error is in the submap's frame, rotated by
/// `yaw_rad` from the local frame of `covariance_local`: σ_m along the covariance's best-constrained
/// direction, up to `max_anisotropy` × σ_m across it (SlamBackEndOptions::intra_submap_max_anisotropy).
Eigen::Matrix3d ShapedSqrtInformation(double sigma_m, double sigma_rad, double max_anisotropy,
                                      const std::optional<Eigen::Matrix2d>& covariance_local,
                                      double yaw_rad) {
  Eigen::Matrix3d sqrt_information = SqrtInformationFromSigmas(sigma_m, sigma_m, sigma_rad);
  if (!(max_anisotropy > 1.0) || !covariance_local.has_value()) return sqrt_information;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw_rad).toRotationMatrix();
  const Eigen::Matrix2d covariance = R.transpose() * *covariance_local * R;
  if (!covariance.allFinite()) return sqrt_information;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(0.5 * (covariance + covariance.transpose()));
  if (eigen.info() != Eigen::Success) return sqrt_information;
  const double lambda_min = eigen.eigenvalues()(0), lambda_max = eigen.eigenvalues()(1);
  if (!(lambda_min > 0.0)) return sqrt_information;
  const double ratio = std::min(std::sqrt(lambda_max / lambda_min), max_anisotropy);
  // Rows: the eigenvectors (the error's components along them), each divided by its σ.
  const Eigen::Vector2d well = eigen.eigenvectors().col(0), weak = eigen.eigenvectors().col(1);
  sqrt_information.row(0).head<2>() = well.transpose() / sigma_m;
  sqrt_information.row(1).head<2>() = weak.transpose() / (sigma_m * ratio);
  return sqrt_information;
}

ScanNodeId ScanNode(int value) { return ScanNodeId{value}; }
SubmapId SubmapNode(int value) { return SubmapId{value}; }

}  // namespace

SlamBackEnd::SlamBackEnd(const SlamBackEndOptions& options)
    : options_(options), graph_(std::make_unique<PoseGraph2D>(ToPoseGraphOptions(options))) {
  assert(options.Validate().empty());
}

SlamBackEnd::~SlamBackEnd() = default;

void SlamBackEnd::AddNode(SlamNode node) { queue_.push_back(std::move(node)); }

std::size_t SlamBackEnd::ProcessQueue() {
  std::vector<SlamNode> queue;
  queue.swap(queue_);
  for (SlamNode& node : queue) {
    const bool query = proposer_ != nullptr && search_enabled_ && node.finished != nullptr;
    AddToGraph(std::move(node));
    const std::size_t index = nodes_.size() - 1;
    if (query) pending_appearance_.push_back({index, finished_.size() - 1});
    const bool due = index % static_cast<std::size_t>(options_.loop_closure_every_n_nodes) == 0;
    if (due && search_enabled_) {
      pending_searches_.push_back(index);  // its points are released once the batch has run
    } else {
      if (due) ++stats_.searches_skipped;
      if (!query) ReleasePoints(index);
    }
    if (++nodes_since_optimization_ >= static_cast<std::size_t>(options_.optimize_every_n_nodes)) {
      RunPendingSearches();
      Optimize();
    }
  }
  RunPendingSearches();
  return queue.size();
}

void SlamBackEnd::Finish() {
  ProcessQueue();
  if (nodes_since_optimization_ > 0 || stats_.optimizations == 0) Optimize();
}

void SlamBackEnd::ReleasePoints(std::size_t node_index) {
  if (!options_.release_node_points) return;
  std::vector<Eigen::Vector2d>().swap(nodes_[node_index].points_sensor);
  std::vector<Eigen::Vector2d>().swap(nodes_[node_index].coarse_points_sensor);
}

Pose2D SlamBackEnd::NodePose(std::size_t i) const { return graph_->ScanPose(ScanNode(nodes_[i].id)); }

Pose2D SlamBackEnd::T_global_grid(const Submap& submap) const {
  return graph_->SubmapPose(SubmapNode(submap_nodes_[static_cast<std::size_t>(submap.id())])) *
         submap.T_local_submap().inverse();
}

int SlamBackEnd::EnsureSubmapNode(const std::shared_ptr<const Submap>& submap) {
  const auto id = static_cast<std::size_t>(submap->id());
  if (id < submap_nodes_.size()) return submap_nodes_[id];
  assert(id == submap_nodes_.size() && "submaps arrive in id order");
  submaps_.push_back(submap);
  submap_nodes_.push_back(graph_->AddSubmapNode(T_global_local_ * submap->T_local_submap()).value);
  submap_last_node_.push_back(0);
  submap_inserted_nodes_.emplace_back();
  submap_last_closure_node_.emplace_back();
  ++stats_.submaps;
  return submap_nodes_.back();
}

void SlamBackEnd::AddToGraph(SlamNode node) {
  Node added;
  added.id = graph_->AddScanNode(T_global_local_ * node.T_local_base).value;
  added.T_local_base = node.T_local_base;
  added.stamp = node.stamp;
  added.has_odometry = node.T_odom_base.has_value();
  if (added.has_odometry) added.T_odom_base = *node.T_odom_base;
  added.T_base_sensor = node.T_base_sensor;
  if (!nodes_.empty()) {
    added.path_m = nodes_.back().path_m +
                   (node.T_local_base.translation() - nodes_.back().T_local_base.translation()).norm();
  }
  added.points_sensor = std::move(node.points_sensor);
  added.coarse_points_sensor =
      AdaptiveVoxelFilter(options_.loop_closure_voxel_filter).Filter(added.points_sensor);
  const std::size_t index = nodes_.size();
  // Shaped only where an odometry constraint can hold the direction the match sees least; without odometry
  // a weaker constraint would only lose information (CSAIL without odometry: all 0.0422 → 0.0437 m).
  const std::optional<Eigen::Matrix2d> shape =
      added.has_odometry ? node.match_translation_covariance : std::optional<Eigen::Matrix2d>();
  for (const std::shared_ptr<const Submap>& submap : node.submaps) {
    const SubmapId submap_id = SubmapNode(EnsureSubmapNode(submap));
    submap_last_node_[static_cast<std::size_t>(submap->id())] = index;
    submap_inserted_nodes_[static_cast<std::size_t>(submap->id())].push_back(index);
    graph_->AddSubmapConstraint(
        ConstraintKind::kIntraSubmap, submap_id, ScanNode(added.id),
        submap->T_local_submap().inverse() * node.T_local_base,
        ShapedSqrtInformation(options_.intra_submap_sigma_m, options_.intra_submap_sigma_rad,
                              options_.intra_submap_max_anisotropy, shape, submap->T_local_submap().yaw()));
  }
  if (!nodes_.empty() && nodes_.back().has_odometry && added.has_odometry) {
    const Pose2D delta = nodes_.back().T_odom_base.inverse() * added.T_odom_base;
    const double distance_m = delta.translation().norm();
    const double sigma_m = options_.odometry_sigma_m + options_.odometry_sigma_per_m * distance_m;
    const double sigma_rad = options_.odometry_sigma_rad + options_.odometry_sigma_rad_per_m * distance_m;
    graph_->AddOdometryConstraint(ScanNode(nodes_.back().id), ScanNode(added.id), delta,
                                  SqrtInformationFromSigmas(sigma_m, sigma_m, sigma_rad));
  }
  nodes_.push_back(std::move(added));
  ++stats_.nodes;
  if (node.finished) {
    EnsureSubmapNode(node.finished);
    const ProbabilityGrid grid = ProbabilityGrid::FromOccupancyGrid(node.finished->grid());
    const auto id = static_cast<std::size_t>(node.finished->id());
    finished_.push_back({node.finished,
                         std::make_unique<BranchAndBoundScanMatcher>(grid, options_.loop_closure),
                         submap_last_node_[id], std::move(submap_inserted_nodes_[id])});
    std::vector<std::size_t>().swap(submap_inserted_nodes_[id]);
    ++stats_.finished_submaps;
  }
}

void SlamBackEnd::FindLoopClosureCandidates(std::size_t node_index,
                                            std::vector<LoopClosureSearch>* searches) {
  const Pose2D T_global_base = graph_->ScanPose(ScanNode(nodes_[node_index].id));
  std::vector<std::pair<double, std::size_t>> candidates;  // (distance, index into finished_)
  for (std::size_t i = 0; i < finished_.size(); ++i) {
    // The node is in that submap, or close after it: not a loop. (A submap finished after the node was
    // added always lands here, so the candidates do not depend on when the batch runs.)
    if (finished_[i].last_node + static_cast<std::size_t>(options_.min_loop_node_separation) > node_index)
      continue;
    double distance_m = std::numeric_limits<double>::infinity();
    for (const std::size_t n : finished_[i].nodes) {
      const Eigen::Vector2d offset = NodePose(n).translation() - T_global_base.translation();
      distance_m = std::min(distance_m, offset.norm());
    }
    if (distance_m <= options_.loop_closure_search_distance_m) candidates.emplace_back(distance_m, i);
  }
  std::sort(candidates.begin(), candidates.end());  // ties broken by index: deterministic
  const auto budget = static_cast<std::size_t>(options_.max_candidates_per_node);
  if (candidates.size() > budget) {
    stats_.candidates_skipped += candidates.size() - budget;
    candidates.resize(budget);
  }
  for (const auto& candidate : candidates) {
    // Tracked: the last optimisation kept a closure to this submap from a node a short path back.
    const std::optional<std::size_t>& last =
        submap_last_closure_node_[static_cast<std::size_t>(finished_[candidate.second].submap->id())];
    const bool tracked =
        options_.tracked_loop_closure_path_m > 0.0 && last.has_value() && *last <= node_index &&
        nodes_[node_index].path_m - nodes_[*last].path_m <= options_.tracked_loop_closure_path_m;
    searches->push_back({node_index, candidate.second, tracked, std::nullopt});
  }
}

void SlamBackEnd::RunAppearanceQueries() {
  for (const AppearanceQuery& query : pending_appearance_) {
    // The database holds the submaps that finished far enough before the node (as for the searches by
    // distance); finished_ is in finishing order, which is the order of their last nodes.
    while (proposer_added_ < finished_.size() &&
           finished_[proposer_added_].last_node +
                   static_cast<std::size_t>(options_.min_loop_node_separation) <=
               query.node_index) {
      const std::shared_ptr<const Submap>& submap = finished_[proposer_added_].submap;
      proposer_->AddSubmap(submap, T_global_grid(*submap));
      ++proposer_added_;
    }
    const Node& node = nodes_[query.node_index];
    ++stats_.appearance_queries;
    const std::optional<LoopClosureProposal> proposal = proposer_->Propose(
        finished_[query.finished_index].submap, node.T_local_base * node.T_base_sensor, node.points_sensor);
    if (!proposal.has_value()) continue;
    ++stats_.appearance_proposals;
    const FinishedSubmap* candidate = nullptr;
    for (std::size_t i = 0; i < proposer_added_ && candidate == nullptr; ++i)
      if (finished_[i].submap->id() == proposal->submap_id) candidate = &finished_[i];
    assert(candidate != nullptr && "a proposal names a submap in the database");
    const Pose2D initial_T_grid_sensor =
        T_global_grid(*candidate->submap).inverse() * proposal->T_global_sensor;
    const std::optional<Pose2D> T_submap_base =
        MatchLoopClosureFrom(query.node_index, *candidate, initial_T_grid_sensor, true);
    if (RecordSearch(query.node_index, candidate->submap->id(), true, T_submap_base))
      ++stats_.appearance_closures;
  }
}

bool SlamBackEnd::RecordSearch(std::size_t node_index, int submap_id, bool tracked,
                               const std::optional<Pose2D>& T_submap_base) {
  ++stats_.loop_closures_tried;
  if (tracked) ++stats_.tracked_searches;
  if (!T_submap_base.has_value()) {
    ++stats_.loop_closures_rejected;
    return false;
  }
  ++stats_.loop_closures_accepted;
  AddLoopClosure(node_index, submap_id, *T_submap_base);
  return true;
}

void SlamBackEnd::RunPendingSearches() {
  RunAppearanceQueries();
  std::vector<LoopClosureSearch> searches;
  for (const std::size_t node_index : pending_searches_) FindLoopClosureCandidates(node_index, &searches);
  parallel_for_(searches.size(), [this, &searches](std::size_t i) {
    LoopClosureSearch& search = searches[i];
    search.T_submap_base =
        MatchLoopClosure(search.node_index, finished_[search.finished_index], search.tracked);
  });
  for (const LoopClosureSearch& search : searches) {
    RecordSearch(search.node_index, finished_[search.finished_index].submap->id(), search.tracked,
                 search.T_submap_base);
  }
  // Their points are not read again (ReleasePoints twice is harmless: a node can be in both lists).
  for (const std::size_t node_index : pending_searches_) ReleasePoints(node_index);
  for (const AppearanceQuery& query : pending_appearance_) ReleasePoints(query.node_index);
  pending_searches_.clear();
  pending_appearance_.clear();
}

std::optional<Pose2D> SlamBackEnd::MatchLoopClosure(std::size_t node_index, const FinishedSubmap& candidate,
                                                    bool tracked) const {
  const Node& node = nodes_[node_index];
  const Pose2D T_global_sensor = graph_->ScanPose(ScanNode(node.id)) * node.T_base_sensor;
  return MatchLoopClosureFrom(node_index, candidate,
                              T_global_grid(*candidate.submap).inverse() * T_global_sensor, tracked);
}

std::optional<Pose2D> SlamBackEnd::MatchLoopClosureFrom(std::size_t node_index,
                                                        const FinishedSubmap& candidate,
                                                        const Pose2D& initial_T_grid_sensor,
                                                        bool tracked) const {
  const Node& node = nodes_[node_index];
  const Submap& submap = *candidate.submap;
  const BranchAndBoundResult coarse =
      tracked ? candidate.matcher->MatchInWindow(initial_T_grid_sensor, node.coarse_points_sensor,
                                                 options_.tracked_window_m, options_.tracked_window_m,
                                                 options_.tracked_window_yaw_rad)
              : candidate.matcher->Match(initial_T_grid_sensor, node.coarse_points_sensor);
  if (!coarse.found) return std::nullopt;
  const ScanToMapMatcher& matcher = submap.matcher();
  const int coarsest = std::min(options_.loop_closure_refinement_levels, matcher.levels()) - 1;
  const ScanMatchResult refined = matcher.MatchLevels(node.points_sensor, coarse.T_map_sensor, coarsest, 0);
  if (!refined.usable()) return std::nullopt;
  const Pose2D correction = coarse.T_map_sensor.inverse() * refined.T_map_sensor;
  if (correction.translation().norm() > options_.max_refinement_correction_m) return std::nullopt;
  return submap.T_local_submap().inverse() * refined.T_map_sensor * node.T_base_sensor.inverse();
}

void SlamBackEnd::ExportState(SlamState* state) const {
  state->submaps.clear();
  for (const std::shared_ptr<const Submap>& submap : submaps_) {
    state->submaps.push_back(
        {submap, graph_->SubmapPose(SubmapNode(submap_nodes_[static_cast<std::size_t>(submap->id())])), {}});
  }
  state->nodes.clear();
  for (const Node& node : nodes_)
    state->nodes.push_back({node.stamp, graph_->ScanPose(ScanNode(node.id)), node.T_local_base});
  // The constraints of the last solution: a closure the gate left out of it is not part of the map.
  state->constraints.clear();
  for (const PoseGraphConstraint& c : graph_->constraints())
    if (c.enabled) state->constraints.push_back(c);
  state->T_global_local = T_global_local_;
}

void SlamBackEnd::AddLoopClosureForTesting(std::size_t node, int submap_id, const Pose2D& T_submap_base) {
  AddLoopClosure(node, submap_id, T_submap_base);
}

void SlamBackEnd::AddLoopClosure(std::size_t node, int submap_id, const Pose2D& T_submap_base) {
  graph_->AddSubmapConstraint(
      ConstraintKind::kLoopClosure, SubmapNode(submap_nodes_[static_cast<std::size_t>(submap_id)]),
      ScanNode(nodes_[node].id), T_submap_base,
      SqrtInformationFromSigmas(options_.loop_closure_sigma_m, options_.loop_closure_sigma_m,
                                options_.loop_closure_sigma_rad));
}

void SlamBackEnd::Optimize() {
  nodes_since_optimization_ = 0;
  if (nodes_.empty()) return;
  // Two passes: every closure, then without those the solution contradicts (each optimisation judges every
  // closure afresh, so one disabled while the graph was still drifted counts again once it fits).
  graph_->EnableAllConstraints();
  PoseGraphSummary summary = graph_->Optimize();
  ++stats_.optimizations;
  stats_.optimizer_iterations += summary.iterations;
  stats_.optimizer_solve_time_s += summary.solve_time_s;
  stats_.loop_closures_disabled = 0;
  if (options_.loop_closure_max_residual_sigmas > 0.0) {
    stats_.loop_closures_disabled = graph_->GateLoopClosures(options_.loop_closure_max_residual_sigmas);
    if (stats_.loop_closures_disabled > 0) {
      summary = graph_->Optimize();
      stats_.optimizer_iterations += summary.iterations;
      stats_.optimizer_solve_time_s += summary.solve_time_s;
    }
  }
  T_global_local_ = GlobalFromLocal(graph_->ScanPose(ScanNode(nodes_.back().id)), nodes_.back().T_local_base);
  for (std::size_t i = 0; i < proposer_added_; ++i)
    proposer_->SetSubmapPose(finished_[i].submap->id(), T_global_grid(*finished_[i].submap));
  // The closures this solution kept, for the tracked searches of the next batches.
  for (std::optional<std::size_t>& last : submap_last_closure_node_) last.reset();
  for (const PoseGraphConstraint& c : graph_->constraints()) {
    if (c.kind != ConstraintKind::kLoopClosure || !c.enabled) continue;
    const auto scan = static_cast<std::size_t>(c.to_scan.value);
    const auto submap = std::find(submap_nodes_.begin(), submap_nodes_.end(), c.submap.value);
    assert(scan < nodes_.size() && nodes_[scan].id == c.to_scan.value && submap != submap_nodes_.end());
    std::optional<std::size_t>& last =
        submap_last_closure_node_[static_cast<std::size_t>(submap - submap_nodes_.begin())];
    if (!last.has_value() || *last < scan) last = scan;
  }
}

}  // namespace wsdf
