// wsdf-ctl: talks to a running wsdf-slamd over its pose socket (docs/PROTOCOL.md).
//   wsdf-ctl [--socket PATH | --tcp HOST:PORT] [--timeout-s S] pose | status | relocalise
//   wsdf-ctl subscribe [--rate-hz R] [--count N] [--tum] [--idle-timeout-s S]
//   wsdf-ctl save-map NAME
//   wsdf-ctl set-pose X Y YAW          (metres, metres, radians; `--` before negative values)
// Exit status: 0 ok, 1 the daemon replied with an error, 2 usage, 3 cannot connect, 4 no reply in time or
// the connection closed.
#include <cmath>
#include <iostream>
#include <string>

// GCC 12 at -O2 reports a false "potential null pointer dereference" inside CLI11's own headers (see
// tools/eval/eval_main.cc).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "tools/ctl/ctl_command.h"
#include "daemon/version/build_info.h"

int main(int argc, char** argv) {
  using namespace wsdf::ctl;
  CLI::App app{"wsdf-ctl: query and command a running wsdf-slamd over its pose socket"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-ctl"));
  app.require_subcommand(1);
  CtlTarget target;
  double timeout_s = 5.0;
  auto* socket_option =
      app.add_option("--socket", target.unix_socket_path, "Unix socket of the daemon")->capture_default_str();
  app.add_option("--tcp", target.tcp_host_port, "HOST:PORT of the daemon's TCP socket instead")
      ->excludes(socket_option);
  app.add_option("--timeout-s", timeout_s, "How long to wait to connect and for each reply")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 3600.0));

  app.add_subcommand("pose", "Print the latest pose (one JSON line)");
  app.add_subcommand("status", "Print the daemon's status (one JSON line)");
  app.add_subcommand("relocalise", "Start a global relocalisation");
  SubscribeOptions subscribe;
  double idle_timeout_s = 0.0;
  auto* subscribe_command = app.add_subcommand("subscribe", "Print poses as they come");
  subscribe_command->add_option("--rate-hz", subscribe.rate_hz, "At most this many poses per second; 0 = all")
      ->check(CLI::Range(0.0, 10000.0));
  subscribe_command->add_option("--count", subscribe.count, "Stop after N poses; 0 = until interrupted");
  subscribe_command->add_flag("--tum", subscribe.tum, "TUM lines: stamp x y z qx qy qz qw");
  subscribe_command
      ->add_option("--idle-timeout-s", idle_timeout_s, "Fail when no pose comes for S s; 0 = wait")
      ->check(CLI::Range(0.0, 86400.0));
  std::string map_name;
  auto* save_command =
      app.add_subcommand("save-map", "Save the map under NAME in the daemon's state directory");
  save_command->add_option("NAME", map_name, "[A-Za-z0-9_-]{1,64}")->required();
  double x_m = 0, y_m = 0, yaw_rad = 0;
  auto* set_pose_command = app.add_subcommand("set-pose", "Set the robot's pose in the map (m, m, rad)");
  set_pose_command->add_option("X", x_m)->required();
  set_pose_command->add_option("Y", y_m)->required();
  set_pose_command->add_option("YAW", yaw_rad)->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  target.timeout = std::chrono::milliseconds(static_cast<long>(std::lround(timeout_s * 1000.0)));
  subscribe.idle_timeout = std::chrono::milliseconds(static_cast<long>(std::lround(idle_timeout_s * 1000.0)));

  const std::string command = app.get_subcommands().front()->get_name();
  if (command == "subscribe") return RunSubscribe(target, subscribe, std::cout, std::cerr);
  nlohmann::json request;
  if (command == "pose") request = {{"request", "get_pose"}};
  if (command == "status") request = {{"request", "status"}};
  if (command == "relocalise") request = {{"request", "relocalise"}};
  if (command == "save-map") request = {{"request", "save_map"}, {"name", map_name}};
  if (command == "set-pose") request = {{"request", "set_pose"}, {"x", x_m}, {"y", y_m}, {"yaw", yaw_rad}};
  return RunRequest(target, request, std::cout, std::cerr);
}
