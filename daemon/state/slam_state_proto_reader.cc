#include "daemon/state/slam_state_proto_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <utility>

#include "core/matching/hector_gn_matcher.h"
#include "core/matching/wsdf_lm_matcher.h"

namespace wsdf {
namespace {

/// See slam_state_codec.cc: bounds on saved cell indices.
constexpr int kMaxCellIndex = 1 << 20;
constexpr int kMaxLayerExtentCells = 1 << 15;
/// Resolutions a loaded map may have, metres (a tiny one would overflow cell indices).
constexpr double kMinResolutionM = 1e-3;
constexpr double kMaxResolutionM = 10.0;

bool Finite(double value) { return std::isfinite(value); }

}  // namespace

bool SlamStateProtoReader::Fail(const std::string& what) {
  if (error_.empty()) error_ = "invalid state: " + what;
  return false;
}

bool SlamStateProtoReader::ReadPose(const state::Pose2D& message, const char* what, Pose2D* pose) {
  if (!Finite(message.x_m()) || !Finite(message.y_m()) || !Finite(message.yaw_rad()))
    return Fail(std::string(what) + " is not finite");
  *pose = Pose2D(message.x_m(), message.y_m(), message.yaw_rad());
  return true;
}

bool SlamStateProtoReader::ReadOccupancyOptions(const state::OccupancyGridOptions& message,
                                                OccupancyGridOptions* options) {
  options->resolution_m = message.resolution_m();
  options->hit_probability = message.hit_probability();
  options->miss_probability = message.miss_probability();
  options->max_log_odds = message.max_log_odds();
  if (!(options->resolution_m >= kMinResolutionM && options->resolution_m <= kMaxResolutionM))
    return Fail("occupancy grid resolution out of range");
  if (const std::string error = options->Validate(); !error.empty()) return Fail(error);
  return true;
}

bool SlamStateProtoReader::ReadMapOptions(const state::MapOptions& message, FrontEndOptions* options) {
  FrontEndOptions map;
  map.submaps = base_.submaps;  // what an older file does not say stays as configured
  if (!ParseFrontEndKind(message.front_end_kind(), &map.kind))
    return Fail("unknown front-end kind '" + message.front_end_kind() + "'");
  WsdfMapOptions& w = map.wsdf_lm.map;
  map.wsdf_lm.levels = message.wsdf_levels();
  w.resolution_m = message.wsdf_resolution_m();
  w.update_radius_cells = message.wsdf_update_radius_cells();
  w.min_points_per_fit = message.wsdf_min_points_per_fit();
  w.deming_error_variance_ratio = message.wsdf_deming_error_variance_ratio();
  w.weight.min_distance_m = message.wsdf_weight_min_distance_m();
  w.weight.max_distance_m = message.wsdf_weight_max_distance_m();
  w.weight.max_weight = message.wsdf_weight_max_weight();
  w.weight.skip_ratio = message.wsdf_weight_skip_ratio();
  w.weight.max_accumulated_weight = message.wsdf_weight_max_accumulated_weight();
  map.hector_gn.levels = message.hector_levels();
  SubmapOptions& submaps = map.submaps;
  submaps.scans_per_submap = message.scans_per_submap();
  if (message.has_submap_min_path_length_m()) submaps.min_path_length_m = message.submap_min_path_length_m();
  if (message.has_max_scans_per_submap()) submaps.max_scans_per_submap = message.max_scans_per_submap();
  if (message.has_submap_max_path_length_m()) submaps.max_path_length_m = message.submap_max_path_length_m();
  if (message.has_min_scans_per_submap()) submaps.min_scans_per_submap = message.min_scans_per_submap();
  if (!ReadOccupancyOptions(message.hector_map(), &map.hector_gn.map) ||
      !ReadOccupancyOptions(message.submap_grid(), &map.submaps.grid) ||
      !ReadPose(message.t_base_sensor(), "T_base_sensor", &map.T_base_sensor))
    return false;
  if (!(w.resolution_m >= kMinResolutionM && w.resolution_m <= kMaxResolutionM))
    return Fail("wsdf resolution out of range");
  if (!map.submaps.enabled()) return Fail("the map has no submaps");
  *options = WithMapShape(base_, map);
  if (const std::string error = options->Validate(); !error.empty()) return Fail(error);
  return true;
}

bool SlamStateProtoReader::CheckCells(const google::protobuf::RepeatedField<std::int32_t>& x,
                                      const google::protobuf::RepeatedField<std::int32_t>& y, int values,
                                      const char* what) {
  if (x.size() != y.size() || x.size() != values)
    return Fail(std::string(what) + ": cell arrays of different lengths");
  if (x.empty()) return true;
  const auto [min_x, max_x] = std::minmax_element(x.begin(), x.end());
  const auto [min_y, max_y] = std::minmax_element(y.begin(), y.end());
  if (*min_x < -kMaxCellIndex || *max_x > kMaxCellIndex || *min_y < -kMaxCellIndex || *max_y > kMaxCellIndex)
    return Fail(std::string(what) + ": cell index out of range");
  if (*max_x - *min_x > kMaxLayerExtentCells || *max_y - *min_y > kMaxLayerExtentCells)
    return Fail(std::string(what) + ": cells spread over too large an area");
  return true;
}

bool SlamStateProtoReader::ReadWsdfLayer(const state::WsdfLayer& message, WsdfMap* map) {
  const int n = message.distance_m_size();
  if (message.weight_size() != n || message.max_update_weight_size() != n)
    return Fail("wsdf layer: value arrays of different lengths");
  if (!CheckCells(message.x(), message.y(), n, "wsdf layer")) return false;
  for (int i = 0; i < n; ++i) {
    WsdfCell cell;
    cell.distance_m = message.distance_m(i);
    cell.weight = message.weight(i);
    cell.max_update_weight = message.max_update_weight(i);
    if (!std::isfinite(cell.distance_m) || !std::isfinite(cell.weight) || !(cell.weight > 0.0f) ||
        !std::isfinite(cell.max_update_weight) || !(cell.max_update_weight >= 0.0f))
      return Fail("wsdf layer: a cell is not finite or not known");
    map->RestoreCell(Eigen::Vector2i(message.x(i), message.y(i)), cell);
  }
  return true;
}

bool SlamStateProtoReader::ReadOccupancyLayer(const state::OccupancyLayer& message, OccupancyGrid* grid) {
  const int n = message.log_odds_size();
  if (message.last_update_size() != n) return Fail("occupancy layer: value arrays of different lengths");
  if (!CheckCells(message.x(), message.y(), n, "occupancy layer")) return false;
  for (int i = 0; i < n; ++i) {
    OccupancyCell cell;
    cell.log_odds = message.log_odds(i);
    cell.last_update = message.last_update(i);
    if (!std::isfinite(cell.log_odds) || cell.last_update == 0)
      return Fail("occupancy layer: a cell is not finite or not known");
    grid->RestoreCell(Eigen::Vector2i(message.x(i), message.y(i)), cell);
  }
  return true;
}

bool SlamStateProtoReader::ReadDescription(const state::Submap& message, SlamStateSubmapDescription* out) {
  const state::BowVector& bow = message.bow();
  if (bow.word_id_size() != bow.weight_size()) return Fail("bag-of-words arrays of different lengths");
  for (int i = 0; i < bow.word_id_size(); ++i) {
    if (!Finite(bow.weight(i)) || bow.weight(i) < 0.0)
      return Fail("bag-of-words weight is negative or not finite");
    if (i > 0 && bow.word_id(i) <= bow.word_id(i - 1)) return Fail("bag-of-words word ids not increasing");
    out->bow.push_back({bow.word_id(i), bow.weight(i)});
  }
  const state::SubmapFeatures& features = message.features();
  const std::size_t count = static_cast<std::size_t>(features.x_m_size());
  if (features.y_m_size() != features.x_m_size() || features.descriptors().size() != count * 32)
    return Fail("submap features: keypoint and descriptor arrays of different lengths");
  out->keypoints_m.reserve(count);
  out->descriptors.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const int k = static_cast<int>(i);
    if (!Finite(features.x_m(k)) || !Finite(features.y_m(k))) return Fail("submap keypoint is not finite");
    out->keypoints_m.emplace_back(features.x_m(k), features.y_m(k));
    std::memcpy(out->descriptors[i].data(), features.descriptors().data() + 32 * i, 32);
  }
  return true;
}

bool SlamStateProtoReader::ReadSubmap(const state::Submap& message, int id, const FrontEndOptions& options,
                                      SlamStateSubmap* out) {
  if (message.id() != id) return Fail("submap ids are not 0, 1, 2, ...");
  Pose2D T_local_submap;
  if (!ReadPose(message.t_local_submap(), "T_local_submap", &T_local_submap) ||
      !ReadPose(message.t_global_submap(), "T_global_submap", &out->T_global_submap))
    return false;
  std::unique_ptr<ScanToMapMatcher> matcher;
  if (options.kind == FrontEndKind::kWsdfLm) {
    if (message.wsdf_levels_size() != options.wsdf_lm.levels || message.occupancy_levels_size() != 0)
      return Fail("submap levels do not match the front-end's pyramid");
    auto wsdf = std::make_unique<WsdfLmMatcher>(options.wsdf_lm);
    for (int l = 0; l < options.wsdf_lm.levels; ++l) {
      if (!ReadWsdfLayer(message.wsdf_levels(l), &wsdf->mutable_level(l))) return false;
    }
    matcher = std::move(wsdf);
  } else {
    if (message.occupancy_levels_size() != options.hector_gn.levels || message.wsdf_levels_size() != 0)
      return Fail("submap levels do not match the front-end's pyramid");
    auto hector = std::make_unique<HectorGnMatcher>(options.hector_gn);
    for (int l = 0; l < options.hector_gn.levels; ++l) {
      if (!ReadOccupancyLayer(message.occupancy_levels(l), &hector->mutable_level(l))) return false;
    }
    matcher = std::move(hector);
  }
  OccupancyGrid grid(options.submaps.grid);
  if (!ReadOccupancyLayer(message.grid(), &grid)) return false;
  if (!ReadDescription(message, &out->description)) return false;
  out->submap = Submap::Restore(id, T_local_submap, std::move(matcher), std::move(grid),
                                static_cast<std::size_t>(message.num_scans()));
  return true;
}

bool SlamStateProtoReader::ReadConstraint(const state::Constraint& message, std::size_t nodes,
                                          std::size_t submaps, PoseGraphConstraint* out) {
  const auto scan_ok = [nodes](std::int32_t id) { return id >= 0 && static_cast<std::size_t>(id) < nodes; };
  switch (message.kind()) {
    case state::Constraint::ODOMETRY:
      out->kind = ConstraintKind::kOdometry;
      if (!scan_ok(message.from_scan())) return Fail("odometry constraint from an unknown node");
      break;
    case state::Constraint::INTRA_SUBMAP:
    case state::Constraint::LOOP_CLOSURE:
      out->kind = message.kind() == state::Constraint::INTRA_SUBMAP ? ConstraintKind::kIntraSubmap
                                                                    : ConstraintKind::kLoopClosure;
      if (message.submap() < 0 || static_cast<std::size_t>(message.submap()) >= submaps)
        return Fail("constraint to an unknown submap");
      break;
    default:
      return Fail("unknown constraint kind");
  }
  if (!scan_ok(message.to_scan())) return Fail("constraint to an unknown node");
  if (message.sqrt_information_size() != 9) return Fail("sqrt_information must have 9 entries");
  out->from_scan = ScanNodeId{message.from_scan()};
  out->submap = SubmapId{message.submap()};
  out->to_scan = ScanNodeId{message.to_scan()};
  if (!ReadPose(message.t_from_to(), "constraint pose", &out->T_from_to)) return false;
  for (int i = 0; i < 9; ++i) {
    const double value = message.sqrt_information(i);
    if (!Finite(value)) return Fail("sqrt_information is not finite");
    out->sqrt_information(i / 3, i % 3) = value;
  }
  return true;
}

bool SlamStateProtoReader::Read(const state::SlamState& message, SlamState* out) {
  if (!ReadMapOptions(message.map_options(), &out->front_end)) return false;
  out->submaps.resize(static_cast<std::size_t>(message.submaps_size()));
  for (int i = 0; i < message.submaps_size(); ++i) {
    if (!ReadSubmap(message.submaps(i), i, out->front_end, &out->submaps[static_cast<std::size_t>(i)]))
      return false;
  }
  for (const state::ScanNode& node : message.nodes()) {
    SlamStateNode read;
    read.stamp = SensorTime(SensorDuration(node.stamp_ns()));
    if (!ReadPose(node.t_global_base(), "node pose", &read.T_global_base) ||
        !ReadPose(node.t_local_base(), "node pose", &read.T_local_base))
      return false;
    out->nodes.push_back(read);
  }
  for (const state::Constraint& constraint : message.constraints()) {
    PoseGraphConstraint read;
    if (!ReadConstraint(constraint, out->nodes.size(), out->submaps.size(), &read)) return false;
    out->constraints.push_back(read);
  }
  if (!ReadPose(message.t_global_local(), "T_global_local", &out->T_global_local)) return false;
  out->vocabulary_id = message.vocabulary_id();
  out->features_id = message.features_id();
  return true;
}

}  // namespace wsdf
