#include "daemon/state/slam_state_codec.h"

#include <zlib.h>

#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>

#include "core/matching/hector_gn_matcher.h"
#include "core/matching/wsdf_lm_matcher.h"
#include "daemon/state/slam_state_proto_reader.h"
#include "slam_state.pb.h"

namespace wsdf {
namespace {

constexpr std::size_t kHeaderBytes = 8 + 4 + 8;
constexpr std::size_t kChecksumBytes = 4;

// ---- Little-endian framing -------------------------------------------------------------------------------

void AppendLe(std::uint64_t value, int bytes, std::string* out) {
  for (int i = 0; i < bytes; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xffu));
}

std::uint64_t ReadLe(std::string_view bytes, std::size_t offset, int count) {
  std::uint64_t value = 0;
  for (int i = 0; i < count; ++i)
    value |=
        static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(i)]))
        << (8 * i);
  return value;
}

std::uint32_t Crc32(std::string_view bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  std::size_t done = 0;
  while (done < bytes.size()) {  // crc32 takes a uInt length: feed it in chunks
    const std::size_t chunk = std::min<std::size_t>(bytes.size() - done, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + done), static_cast<uInt>(chunk));
    done += chunk;
  }
  return static_cast<std::uint32_t>(crc);
}

// ---- Encoding ---------------------------------------------------------------------------------------------

void ToProto(const Pose2D& pose, state::Pose2D* out) {
  out->set_x_m(pose.x());
  out->set_y_m(pose.y());
  out->set_yaw_rad(pose.yaw());
}

void ToProto(const OccupancyGridOptions& options, state::OccupancyGridOptions* out) {
  out->set_resolution_m(options.resolution_m);
  out->set_hit_probability(options.hit_probability);
  out->set_miss_probability(options.miss_probability);
  out->set_max_log_odds(options.max_log_odds);
}

void ToProto(const FrontEndOptions& o, state::MapOptions* out) {
  out->set_front_end_kind(std::string(ToString(o.kind)));
  const WsdfMapOptions& w = o.wsdf_lm.map;
  out->set_wsdf_levels(o.wsdf_lm.levels);
  out->set_wsdf_resolution_m(w.resolution_m);
  out->set_wsdf_update_radius_cells(w.update_radius_cells);
  out->set_wsdf_min_points_per_fit(w.min_points_per_fit);
  out->set_wsdf_deming_error_variance_ratio(w.deming_error_variance_ratio);
  out->set_wsdf_weight_min_distance_m(w.weight.min_distance_m);
  out->set_wsdf_weight_max_distance_m(w.weight.max_distance_m);
  out->set_wsdf_weight_max_weight(w.weight.max_weight);
  out->set_wsdf_weight_skip_ratio(w.weight.skip_ratio);
  out->set_wsdf_weight_max_accumulated_weight(w.weight.max_accumulated_weight);
  out->set_hector_levels(o.hector_gn.levels);
  ToProto(o.hector_gn.map, out->mutable_hector_map());
  out->set_scans_per_submap(o.submaps.scans_per_submap);
  out->set_submap_min_path_length_m(o.submaps.min_path_length_m);
  out->set_max_scans_per_submap(o.submaps.max_scans_per_submap);
  out->set_submap_max_path_length_m(o.submaps.max_path_length_m);
  out->set_min_scans_per_submap(o.submaps.min_scans_per_submap);
  ToProto(o.submaps.grid, out->mutable_submap_grid());
  ToProto(o.T_base_sensor, out->mutable_t_base_sensor());
}

void ToProto(const WsdfMap& map, state::WsdfLayer* out) {
  map.cells().ForEachCell([out](const Eigen::Vector2i& index, const WsdfCell& cell) {
    if (!cell.known()) return;
    out->add_x(index.x());
    out->add_y(index.y());
    out->add_distance_m(cell.distance_m);
    out->add_weight(cell.weight);
    out->add_max_update_weight(cell.max_update_weight);
  });
}

void ToProto(const OccupancyGrid& grid, state::OccupancyLayer* out) {
  grid.cells().ForEachCell([out](const Eigen::Vector2i& index, const OccupancyCell& cell) {
    if (!cell.known()) return;
    out->add_x(index.x());
    out->add_y(index.y());
    out->add_log_odds(cell.log_odds);
    out->add_last_update(cell.last_update);
  });
}

void ToProto(FrontEndKind kind, const SlamStateSubmap& saved, state::Submap* out) {
  const Submap& submap = *saved.submap;
  out->set_id(submap.id());
  ToProto(submap.T_local_submap(), out->mutable_t_local_submap());
  ToProto(saved.T_global_submap, out->mutable_t_global_submap());
  out->set_num_scans(submap.num_scans());
  if (kind == FrontEndKind::kWsdfLm) {
    // A reference cast: a matcher of the other kind is a programmer error (std::bad_cast).
    const auto& matcher = dynamic_cast<const WsdfLmMatcher&>(submap.matcher());
    for (int l = 0; l < matcher.levels(); ++l) ToProto(matcher.level(l), out->add_wsdf_levels());
  } else {
    const auto& matcher = dynamic_cast<const HectorGnMatcher&>(submap.matcher());
    for (int l = 0; l < matcher.levels(); ++l) ToProto(matcher.level(l), out->add_occupancy_levels());
  }
  ToProto(submap.grid(), out->mutable_grid());
  const SlamStateSubmapDescription& description = saved.description;
  for (const BowWord& word : description.bow) {
    out->mutable_bow()->add_word_id(word.word_id);
    out->mutable_bow()->add_weight(word.weight);
  }
  state::SubmapFeatures* features = out->mutable_features();
  for (const Eigen::Vector2d& keypoint : description.keypoints_m) {
    features->add_x_m(keypoint.x());
    features->add_y_m(keypoint.y());
  }
  std::string* descriptors = features->mutable_descriptors();
  descriptors->reserve(description.descriptors.size() * 32);
  for (const auto& descriptor : description.descriptors)
    descriptors->append(reinterpret_cast<const char*>(descriptor.data()), descriptor.size());
}

state::Constraint::Kind ToProto(ConstraintKind kind) {
  switch (kind) {
    case ConstraintKind::kOdometry:
      return state::Constraint::ODOMETRY;
    case ConstraintKind::kIntraSubmap:
      return state::Constraint::INTRA_SUBMAP;
    case ConstraintKind::kLoopClosure:
      break;
  }
  return state::Constraint::LOOP_CLOSURE;
}

void ToProto(const PoseGraphConstraint& c, state::Constraint* out) {
  out->set_kind(ToProto(c.kind));
  out->set_from_scan(c.from_scan.value);
  out->set_submap(c.submap.value);
  out->set_to_scan(c.to_scan.value);
  ToProto(c.T_from_to, out->mutable_t_from_to());
  for (int r = 0; r < 3; ++r)
    for (int col = 0; col < 3; ++col) out->add_sqrt_information(c.sqrt_information(r, col));
}

}  // namespace

std::string EncodeSlamState(const SlamState& state) {
  state::SlamState message;
  ToProto(state.front_end, message.mutable_map_options());
  for (const SlamStateSubmap& submap : state.submaps)
    ToProto(state.front_end.kind, submap, message.add_submaps());
  for (const SlamStateNode& node : state.nodes) {
    state::ScanNode* out = message.add_nodes();
    out->set_stamp_ns(node.stamp.time_since_epoch().count());
    ToProto(node.T_global_base, out->mutable_t_global_base());
    ToProto(node.T_local_base, out->mutable_t_local_base());
  }
  for (const PoseGraphConstraint& c : state.constraints) ToProto(c, message.add_constraints());
  ToProto(state.T_global_local, message.mutable_t_global_local());
  message.set_vocabulary_id(state.vocabulary_id);
  message.set_features_id(state.features_id);

  std::string payload;
  const bool serialised = message.SerializeToString(&payload);
  assert(serialised && "a state message always serialises");
  (void)serialised;
  std::string bytes(kSlamStateMagic);
  AppendLe(kSlamStateFormatVersion, 4, &bytes);
  AppendLe(payload.size(), 8, &bytes);
  bytes += payload;
  AppendLe(Crc32(bytes), 4, &bytes);
  return bytes;
}

bool DecodeSlamState(std::string_view bytes, const FrontEndOptions& base, SlamState* state,
                     std::string* error) {
  if (bytes.size() < kHeaderBytes) {
    *error = "truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the " +
             std::to_string(kHeaderBytes) + "-byte header";
    return false;
  }
  if (bytes.substr(0, kSlamStateMagic.size()) != kSlamStateMagic) {
    *error = "not a wsdf-slam state file (its first bytes are not " + std::string(kSlamStateMagic) + ")";
    return false;
  }
  const auto version = static_cast<std::uint32_t>(ReadLe(bytes, 8, 4));
  if (version != kSlamStateFormatVersion) {
    *error = "unsupported format version " + std::to_string(version) + " (this build reads version " +
             std::to_string(kSlamStateFormatVersion) + ")";
    return false;
  }
  const std::uint64_t payload_bytes = ReadLe(bytes, 12, 8);
  const std::size_t available = bytes.size() - kHeaderBytes;
  if (available < kChecksumBytes || payload_bytes > available - kChecksumBytes) {
    *error = "truncated: the header announces " + std::to_string(payload_bytes) +
             " payload bytes and a checksum, the file has " + std::to_string(available) + " bytes after it";
    return false;
  }
  if (payload_bytes != available - kChecksumBytes) {
    *error = "malformed payload: " + std::to_string(available - kChecksumBytes - payload_bytes) +
             " bytes after the checksum";
    return false;
  }
  const std::size_t checked = kHeaderBytes + static_cast<std::size_t>(payload_bytes);
  const auto stored = static_cast<std::uint32_t>(ReadLe(bytes, checked, 4));
  const std::uint32_t computed = Crc32(bytes.substr(0, checked));
  if (stored != computed) {
    *error = "checksum mismatch: the file is corrupted (CRC-32 stored " + std::to_string(stored) +
             ", computed " + std::to_string(computed) + ")";
    return false;
  }
  return DecodeSlamStatePayload(bytes.substr(kHeaderBytes, static_cast<std::size_t>(payload_bytes)), base,
                                state, error);
}

bool DecodeSlamStatePayload(std::string_view payload, const FrontEndOptions& base, SlamState* state,
                            std::string* error) {
  state::SlamState message;
  if (payload.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
      !message.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) {
    *error = "malformed payload: not a wsdf.state.SlamState protobuf message";
    return false;
  }
  SlamState read;
  SlamStateProtoReader reader(base);
  if (!reader.Read(message, &read)) {
    *error = reader.error();
    return false;
  }
  *state = std::move(read);
  return true;
}

}  // namespace wsdf
