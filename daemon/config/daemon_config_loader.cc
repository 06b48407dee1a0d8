#include "daemon/config/daemon_config_loader.h"
#include "daemon/files/map_name.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "daemon/config/can_config_loader.h"
#include "daemon/front_end_config.h"
#include "daemon/live_view/live_view_options_loader.h"
#include "daemon/server/pose_server_options_loader.h"
#include "daemon/slam_config.h"
#include "daemon/yaml_fields.h"

namespace wsdf {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

void ReadPort(YamlFields* fields, const std::string& key, std::uint16_t* port) {
  int value = *port;
  fields->Read(key, &value);
  if (value < 0 || value > 65535)
    return fields->Error(key, "expected a UDP port in [0, 65535] (0 = any free port)");
  *port = static_cast<std::uint16_t>(value);
}

void CheckRange(YamlFields* fields, const std::string& key, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream message;
    message << "out of range: " << value << " not in [" << lo << ", " << hi << "]";
    fields->Error(key, message.str());
  }
}

void CheckRange(YamlFields* fields, const std::string& key, int value, int lo, int hi) {
  if (value < lo || value > hi) {
    fields->Error(key, "out of range: " + std::to_string(value) + " not in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "]");
  }
}

void ReadState(YamlFields fields, const std::filesystem::path& base_directory, StateConfig* state) {
  std::string directory = state->directory.string();
  fields.Read("directory", &directory);
  if (directory.empty()) fields.Error("directory", "must not be empty");
  state->directory = directory;
  fields.Read("final_map_name", &state->final_map_name);
  if (!daemon::IsValidMapName(state->final_map_name))
    fields.Error("final_map_name", "expected 1 to 64 of [A-Za-z0-9_-]");
  fields.Read("save_on_exit", &state->save_on_exit);
  fields.Read("save_state", &state->save_state);
  fields.Read("load_state", &state->load_state);
  if (!state->load_state.empty() && !daemon::IsValidMapName(state->load_state))
    fields.Error("load_state", "expected a map name of 1 to 64 [A-Za-z0-9_-] (never a path), or \"\"");
  const auto read_path = [&](const char* key, std::filesystem::path* path) {
    std::string value = path->string();
    fields.Read(key, &value);
    *path = value;
    if (!value.empty() && path->is_relative()) *path = base_directory / *path;
  };
  read_path("relocalisation_vocabulary", &state->relocalisation_vocabulary);
  read_path("loop_closure_vocabulary", &state->loop_closure_vocabulary);
  fields.Finish();
}

void ReadLidar(YamlFields fields, robosense::RoboSenseDriverOptions* lidar, UdpSourceOptions* udp,
               std::vector<std::string>* errors) {
  std::string model = lidar->model == robosense::RoboSenseModel::kRs16 ? "rs16" : "helios16p";
  fields.Read("model", &model);
  if (const auto parsed = robosense::ParseModelName(model)) {
    lidar->model = *parsed;
  } else {
    fields.Error("model", "expected rs16 or helios16p");
  }
  fields.Read("bind_address", &udp->bind_address);
  ReadPort(&fields, "msop_port", &lidar->msop_port);
  ReadPort(&fields, "difop_port", &lidar->difop_port);
  udp->ports = {lidar->msop_port, lidar->difop_port};
  fields.Read("receive_buffer_bytes", &udp->receive_buffer_bytes);
  CheckRange(&fields, "receive_buffer_bytes", udp->receive_buffer_bytes, 0, 1 << 30);
  fields.Read("multicast_group", &udp->multicast_group);
  fields.Read("data_timeout_s", &udp->data_timeout_s);
  CheckRange(&fields, "data_timeout_s", udp->data_timeout_s, 0.01, 3600.0);
  std::string time_source = lidar->time_source == robosense::TimeSource::kHost ? "host" : "packet";
  fields.Read("time_source", &time_source);
  if (time_source == "host") {
    lidar->time_source = robosense::TimeSource::kHost;
  } else if (time_source == "packet") {
    lidar->time_source = robosense::TimeSource::kPacket;
  } else {
    fields.Error("time_source", "expected host or packet");
  }
  fields.Read("split_azimuth_deg", &lidar->split_azimuth_deg);
  CheckRange(&fields, "split_azimuth_deg", lidar->split_azimuth_deg, 0.0, 359.99);
  fields.Read("min_range_m", &lidar->min_range_m);
  CheckRange(&fields, "min_range_m", lidar->min_range_m, 0.0, 300.0);
  fields.Read("max_range_m", &lidar->max_range_m);
  CheckRange(&fields, "max_range_m", lidar->max_range_m, 0.0, 300.0);
  fields.Read("calibration_file", &lidar->calibration_file);
  fields.Finish();
  if (const std::string error = lidar->Validate(); !error.empty()) errors->push_back("lidar: " + error);
  if (const std::string error = udp->Validate(); !error.empty()) errors->push_back("lidar: " + error);
}

void ReadProjection(YamlFields fields, runtime::SensorToScanOptions* options,
                    std::vector<std::string>* errors) {
  ScanProjectionOptions& p = options->projection;
  std::string mode = p.mode == ProjectionMode::kHeightBand ? "height_band" : "ring_selection";
  fields.Read("mode", &mode);
  if (const auto parsed = ParseProjectionMode(mode)) {
    p.mode = *parsed;
  } else {
    fields.Error("mode", "expected ring_selection or height_band");
  }
  std::vector<int> rings(p.rings.begin(), p.rings.end());
  fields.Read("rings", &rings);
  p.rings.clear();
  for (const int ring : rings) {
    if (ring < 0 || ring > 63) {
      fields.Error("rings", "expected rings in [0, 63]");
      break;
    }
    p.rings.push_back(static_cast<std::uint16_t>(ring));
  }
  fields.Read("z_min_m", &p.z_min_m);
  fields.Read("z_max_m", &p.z_max_m);
  int beams = static_cast<int>(p.beams);
  fields.Read("beams", &beams);
  CheckRange(&fields, "beams", beams, 8, 36000);
  p.beams = static_cast<std::size_t>(std::max(beams, 1));
  fields.Read("min_range_m", &p.min_range_m);
  fields.Read("max_range_m", &p.max_range_m);
  YamlFields mount = fields.Child("mount");
  mount.Read("x_m", &p.mount.x_m);
  mount.Read("y_m", &p.mount.y_m);
  mount.Read("z_m", &p.mount.z_m);
  mount.ReadDegrees("roll_deg", &p.mount.roll_rad);
  mount.ReadDegrees("pitch_deg", &p.mount.pitch_rad);
  mount.ReadDegrees("yaw_deg", &p.mount.yaw_rad);
  mount.Finish();
  YamlFields deskew = fields.Child("deskew");
  deskew.Read("drop_points_without_pose", &p.deskew.drop_points_without_pose);
  deskew.Read("pose_sample_interval_s", &p.deskew.pose_sample_interval_s);
  deskew.Finish();
  fields.Read("max_extrapolation_s", &options->max_extrapolation_s);
  fields.Read("odometry_slack_s", &options->odometry_slack_s);
  int min_points = static_cast<int>(options->min_binned_points);
  fields.Read("min_binned_points", &min_points);
  CheckRange(&fields, "min_binned_points", min_points, 0, 1000000);
  options->min_binned_points = static_cast<std::uint64_t>(std::max(min_points, 0));
  fields.Finish();
  if (const std::string error = options->Validate(); !error.empty())
    errors->push_back("projection: " + error);
}

void ReadCan(YamlFields fields, const std::filesystem::path& base_directory, CanInputConfig* can,
             std::vector<std::string>* errors) {
  fields.Read("enabled", &can->enabled);
  std::string file = can->config_file.string();
  fields.Read("config_file", &file);
  can->config_file = file;
  fields.Read("interface", &can->interface);
  if (can->interface == "unix:")
    fields.Error("interface", "unix: needs a socket path, e.g. unix:/run/wsdf-slamd/can.sock");
  fields.Read("silent_timeout_s", &can->silent_timeout_s);
  CheckRange(&fields, "silent_timeout_s", can->silent_timeout_s, 0.01, 3600.0);
  std::string stamp_clock = can->stamp_clock == CanInputConfig::StampClock::kHost ? "host" : "lidar";
  fields.Read("stamp_clock", &stamp_clock);
  if (stamp_clock == "host") {
    can->stamp_clock = CanInputConfig::StampClock::kHost;
  } else if (stamp_clock == "lidar") {
    can->stamp_clock = CanInputConfig::StampClock::kLidar;
  } else {
    fields.Error("stamp_clock", "expected host or lidar");
  }
  {
    YamlFields fit = fields.Child("clock_fit");
    ClockMapperOptions* o = &can->clock_fit;
    fit.Read("window_s", &o->window_s);
    CheckRange(&fit, "window_s", o->window_s, 0.5, 600.0);
    fit.Read("min_span_s", &o->min_span_s);
    CheckRange(&fit, "min_span_s", o->min_span_s, 0.0, 60.0);
    fit.Read("jump_threshold_s", &o->jump_threshold_s);
    CheckRange(&fit, "jump_threshold_s", o->jump_threshold_s, 0.001, 3600.0);
    fit.Read("max_extrapolation_s", &o->max_extrapolation_s);
    CheckRange(&fit, "max_extrapolation_s", o->max_extrapolation_s, 0.01, 60.0);
    fit.Finish();
    if (const std::string error = o->Validate(); !error.empty()) errors->push_back("can.clock_fit: " + error);
  }
  fields.Finish();
  if (!can->enabled) return;
  if (can->config_file.is_relative()) can->config_file = base_directory / can->config_file;
  std::vector<std::string> can_errors;
  if (const std::optional<CanConfig> loaded = LoadCanConfig(can->config_file, &can_errors)) {
    can->can = *loaded;
    if (!can->interface.empty()) can->can.socket.interface = can->interface;
  } else {
    for (const std::string& e : can_errors) errors->push_back("can.config_file: " + e);
  }
}

void ReadRuntime(YamlFields fields, RuntimeConfig* r) {
  fields.Read("sensor_queue_capacity", &r->sensor_queue_capacity);
  CheckRange(&fields, "sensor_queue_capacity", r->sensor_queue_capacity, 2, 100000);
  fields.Read("back_end_queue_capacity", &r->back_end_queue_capacity);
  CheckRange(&fields, "back_end_queue_capacity", r->back_end_queue_capacity, 2, 100000);
  fields.Read("back_end_nice", &r->back_end_nice);
  CheckRange(&fields, "back_end_nice", r->back_end_nice, 0, 19);
  fields.Read("back_end_threads", &r->back_end_threads);
  CheckRange(&fields, "back_end_threads", r->back_end_threads, 1, 64);
  fields.Read("front_end_priority", &r->front_end_priority);
  CheckRange(&fields, "front_end_priority", r->front_end_priority, 0, 99);
  fields.Read("lock_memory", &r->lock_memory);
  fields.Read("status_interval_s", &r->status_interval_s);
  CheckRange(&fields, "status_interval_s", r->status_interval_s, 0.1, 86400.0);
  fields.Read("lidar_silent_timeout_s", &r->lidar_silent_timeout_s);
  CheckRange(&fields, "lidar_silent_timeout_s", r->lidar_silent_timeout_s, 0.05, 3600.0);
  fields.Read("startup_timeout_s", &r->startup_timeout_s);
  CheckRange(&fields, "startup_timeout_s", r->startup_timeout_s, 0.1, 86400.0);
  fields.Read("shutdown_timeout_s", &r->shutdown_timeout_s);
  CheckRange(&fields, "shutdown_timeout_s", r->shutdown_timeout_s, 0.1, 600.0);
  fields.Read("log_burst", &r->log_burst);
  CheckRange(&fields, "log_burst", r->log_burst, 1, 10000);
  fields.Read("log_window_s", &r->log_window_s);
  CheckRange(&fields, "log_window_s", r->log_window_s, 0.1, 86400.0);
  fields.Finish();
}

}  // namespace

std::optional<DaemonConfig> ParseDaemonConfig(std::string_view yaml_text,
                                              const std::filesystem::path& base_directory,
                                              std::vector<std::string>* errors) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    errors->push_back(std::string("YAML: ") + e.what());
    return std::nullopt;
  }
  const std::size_t errors_before = errors->size();
  DaemonConfig config;
  // The 2D scans the front-end gets are already in the base frame (the projection applied the mount).
  config.front_end.T_base_sensor = Pose2D();
  YamlFields top(root, "", errors);
  ReadState(top.Child("state"), base_directory, &config.state);
  ReadLidar(top.Child("lidar"), &config.lidar, &config.udp, errors);
  ReadProjection(top.Child("projection"), &config.projection, errors);
  ReadCan(top.Child("can"), base_directory, &config.can, errors);
  if (config.can.enabled && config.can.stamp_clock == CanInputConfig::StampClock::kLidar &&
      config.lidar.time_source != robosense::TimeSource::kPacket)
    errors->push_back("can.stamp_clock: lidar needs lidar.time_source: packet (the LiDAR's clock)");
  ReadRuntime(top.Child("runtime"), &config.runtime);
  YamlFields front_end = top.Child("front_end");  // Marks the key as known; read by its own reader below.
  YamlFields slam = top.Child("slam");
  YamlFields localisation = top.Child("localisation");
  YamlFields pose_server = top.Child("pose_server");
  YamlFields live_view = top.Child("live_view");
  top.Finish();
  if (root.IsMap()) {
    for (std::string& e : ReadFrontEndOptions(root["front_end"], &config.front_end)) errors->push_back(e);
    for (std::string& e : ReadSlamOptions(root["slam"], &config.slam)) errors->push_back(e);
    for (std::string& e : ReadLocalisationOptions(root["localisation"], &config.localisation))
      errors->push_back(e);
    for (std::string& e :
         daemon::LoadPoseServerOptions(root["pose_server"], "pose_server", &config.pose_server))
      errors->push_back(e);
    for (std::string& e : daemon::LoadLiveViewOptions(root["live_view"], "live_view", &config.live_view))
      errors->push_back(e);
  }
  if (config.front_end.T_base_sensor.translation().norm() > 0.0 ||
      config.front_end.T_base_sensor.yaw() != 0.0)
    errors->push_back("front_end.sensor_pose: must be zero in the daemon (set projection.mount instead)");
  if (errors->size() > errors_before) return std::nullopt;
  return config;
}

std::optional<DaemonConfig> LoadDaemonConfig(const std::filesystem::path& path,
                                             std::vector<std::string>* errors) {
  std::ifstream in(path);
  if (!in) {
    errors->push_back(path.string() + ": cannot be read");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::vector<std::string> own;
  std::optional<DaemonConfig> config = ParseDaemonConfig(text.str(), path.parent_path(), &own);
  for (const std::string& e : own) errors->push_back(path.string() + ": " + e);
  return config;
}

std::string DescribeDaemonConfig(const DaemonConfig& c) {
  std::ostringstream out;
  out << "state: {directory: " << c.state.directory.string() << ", final_map_name: " << c.state.final_map_name
      << ", save_on_exit: " << c.state.save_on_exit << ", save_state: " << c.state.save_state
      << ", load_state: \"" << c.state.load_state << "\"}\n";
  out << "lidar: {model: " << (c.lidar.model == robosense::RoboSenseModel::kRs16 ? "rs16" : "helios16p")
      << ", bind_address: " << c.udp.bind_address << ", msop_port: " << c.lidar.msop_port
      << ", difop_port: " << c.lidar.difop_port
      << ", time_source: " << (c.lidar.time_source == robosense::TimeSource::kHost ? "host" : "packet")
      << ", receive_buffer_bytes: " << c.udp.receive_buffer_bytes << "}\n";
  const ScanProjectionOptions& p = c.projection.projection;
  out << "projection: {mode: " << (p.mode == ProjectionMode::kHeightBand ? "height_band" : "ring_selection")
      << ", z_min_m: " << p.z_min_m << ", z_max_m: " << p.z_max_m << ", beams: " << p.beams
      << ", min_range_m: " << p.min_range_m << ", max_range_m: " << p.max_range_m
      << ", mount: {x_m: " << p.mount.x_m << ", y_m: " << p.mount.y_m << ", z_m: " << p.mount.z_m
      << ", yaw_deg: " << p.mount.yaw_rad / kRadPerDeg << "}}\n";
  out << "can: {enabled: " << c.can.enabled << ", config_file: " << c.can.config_file.string()
      << ", interface: " << (c.can.enabled ? c.can.can.socket.interface : std::string("-"))
      << ", silent_timeout_s: " << c.can.silent_timeout_s
      << ", stamp_clock: " << (c.can.stamp_clock == CanInputConfig::StampClock::kHost ? "host" : "lidar")
      << ", clock_fit: {window_s: " << c.can.clock_fit.window_s << "}}\n";
  out << "front_end: {kind: " << ToString(c.front_end.kind) << ", use_odometry: " << c.front_end.use_odometry
      << ", resolution_m: " << c.front_end.wsdf_lm.map.resolution_m << "}\n";
  const SlamBackEndOptions& b = c.slam.back_end;
  out << "slam: {scans_per_submap: " << c.slam.default_scans_per_submap
      << ", submap_min_path_length_m: " << c.slam.default_submap_min_path_length_m
      << ", max_scans_per_submap: " << c.slam.default_max_scans_per_submap
      << ", submap_max_path_length_m: " << c.slam.default_submap_max_path_length_m
      << ", min_scans_per_submap: " << c.slam.default_min_scans_per_submap
      << ", pose_graph: {intra_submap_sigma_m: " << b.intra_submap_sigma_m
      << ", intra_submap_max_anisotropy: " << b.intra_submap_max_anisotropy
      << ", loop_closure_sigma_m: " << b.loop_closure_sigma_m
      << ", loop_closure_loss_scale: " << b.loop_closure_loss_scale
      << ", odometry_sigma_m: " << b.odometry_sigma_m << ", odometry_sigma_per_m: " << b.odometry_sigma_per_m
      << "}, loop_closure: {search_distance_m: " << b.loop_closure_search_distance_m
      << ", every_n_nodes: " << b.loop_closure_every_n_nodes << ", min_score: " << b.loop_closure.min_score
      << "}}\n";
  out << "pose_server: {unix_socket_path: " << c.pose_server.unix_socket_path
      << ", tcp_enabled: " << c.pose_server.tcp_enabled << ", tcp: " << c.pose_server.tcp_bind_address << ":"
      << c.pose_server.tcp_port << ", max_clients: " << c.pose_server.max_clients << "}\n";
  out << "live_view: {enabled: " << c.live_view.enabled << ", address: " << c.live_view.bind_address << ":"
      << c.live_view.port << ", max_clients: " << c.live_view.max_clients << "}\n";
  out << "runtime: {front_end_priority: " << c.runtime.front_end_priority
      << ", lock_memory: " << c.runtime.lock_memory
      << ", sensor_queue_capacity: " << c.runtime.sensor_queue_capacity
      << ", back_end_queue_capacity: " << c.runtime.back_end_queue_capacity
      << ", back_end_nice: " << c.runtime.back_end_nice
      << ", back_end_threads: " << c.runtime.back_end_threads
      << ", lidar_silent_timeout_s: " << c.runtime.lidar_silent_timeout_s << "}";
  return out.str();
}

}  // namespace wsdf
