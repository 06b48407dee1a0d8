// wsdf-slamd: live RoboSense LiDAR + CAN odometry in, poses out (see config/wsdf-slamd.yaml,
// systemd/wsdf-slamd.service and docs/PROTOCOL.md).
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "daemon/config/daemon_config_loader.h"
#include "daemon/files/map_name.h"
#include "daemon/live_view/live_view_page.h"
#include "daemon/live_view/live_view_server.h"
#include "daemon/runtime/daemon_logging.h"
#include "daemon/runtime/pipeline.h"
#include "daemon/runtime/supervisor.h"
#include "daemon/server/pose_server.h"
#include "daemon/version/build_info.h"

int main(int argc, char** argv) {
  std::string config_path = "/etc/wsdf-slam/wsdf-slamd.yaml", state_dir, load_state;
  bool check_config = false;
  CLI::App app{"wsdf-slamd: 2D LiDAR SLAM daemon (RoboSense over UDP, odometry over CAN, poses on a socket)"};
  app.add_option("--config", config_path, "Configuration file")->capture_default_str();
  app.add_option("--state-dir", state_dir, "Overrides state.directory (maps and trajectories)");
  app.add_option(
         "--load-state", load_state,
         "Overrides state.load_state: localise in the saved map NAME.wsdfstate of the state directory")
      ->check([](const std::string& name) {
        return wsdf::daemon::IsValidMapName(name)
                   ? std::string()
                   : std::string("expected a map name of 1 to 64 [A-Za-z0-9_-], never a path");
      });
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-slamd"));
  app.add_flag("--check-config", check_config, "Check the configuration, print the effective values, exit");
  CLI11_PARSE(app, argc, argv);
  auto logger = wsdf::runtime::MakeDaemonLogger(wsdf::runtime::StderrIsJournal());
  std::vector<std::string> errors;
  std::optional<wsdf::DaemonConfig> config = wsdf::LoadDaemonConfig(config_path, &errors);
  if (!config) {
    for (const std::string& error : errors) logger->critical("config: {}", error);
    return 2;
  }
  if (!state_dir.empty()) config->state.directory = state_dir;
  if (!load_state.empty()) config->state.load_state = load_state;
  if (check_config) {
    std::printf("%s\n", wsdf::DescribeDaemonConfig(*config).c_str());
    return 0;
  }
  logger->info("{} starting with {}", wsdf::VersionLine("wsdf-slamd"), config_path);
  std::istringstream effective(wsdf::DescribeDaemonConfig(*config));
  for (std::string line; std::getline(effective, line);) logger->info("config: {}", line);
  wsdf::runtime::Supervisor::BlockTerminationSignals();
  wsdf::runtime::Pipeline pipeline(*config, logger);
  if (const std::string error = pipeline.LoadState(); !error.empty()) {  // before any socket opens
    logger->critical("cannot start: {}", error);
    return 1;
  }
  const auto server = wsdf::daemon::PoseServer::Create(pipeline.io(), config->pose_server, &pipeline);
  pipeline.SetPoseListener([server](const wsdf::daemon::PoseMessage& pose) { server->PublishPose(pose); });
  pipeline.AddStatusSection("pose_server", [server] { return server->CountersJson(); });
  if (const std::string error = server->Start(); !error.empty()) {
    logger->critical("cannot start the pose server: {}", error);
    return 1;
  }
  std::shared_ptr<wsdf::daemon::LiveViewServer> live_view;
  if (config->live_view.enabled) {
    live_view = wsdf::daemon::LiveViewServer::Create(pipeline.io(), config->live_view, &pipeline,
                                                     wsdf::daemon::LiveViewPageHtml());
    if (const std::string error = live_view->Start(); !error.empty()) {
      logger->critical("cannot start the live view: {}", error);
      server->Stop();
      return 1;
    }
    pipeline.SetScanObserver([live_view](const wsdf::runtime::ScanObservation& scan) {
      live_view->Publish(scan.pose, scan.scan_base, scan.inserted);
    });
    pipeline.AddStatusSection("live_view", [live_view] { return live_view->CountersJson(); });
    logger->info("live view: http://{}:{}/ (Foxglove WebSocket on the same port)",
                 config->live_view.bind_address, live_view->port());
  }
  pipeline.SetStopHook([server, live_view] {
    server->Stop();
    if (live_view) live_view->Stop();
  });
  if (const std::string error = pipeline.Start(); !error.empty()) {
    logger->critical("cannot start: {}", error);
    server->Stop();
    if (live_view) live_view->Stop();
    return 1;
  }
  logger->info("pose server: unix {} tcp {}:{}", config->pose_server.unix_socket_path,
               config->pose_server.tcp_enabled ? config->pose_server.tcp_bind_address : std::string("off"),
               server->tcp_port());
  return wsdf::runtime::Supervisor(config->runtime, &pipeline, logger).Run();
}
