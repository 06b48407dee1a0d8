// wsdf-replay: a RoboSense capture to a daemon's UDP ports and a candump log to its CAN input, merged in
// time order at 1x, Nx or maximum speed (see tools/replay/README.md).
#include <csignal>
#include <cstdio>
#include <iostream>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"  // GCC 12 flags CLI11's own string code.
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "tools/replay/replay_session.h"
#include "daemon/version/build_info.h"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnSignal(int /*signal*/) { g_stop.store(true); }

/// "max" → 0, else a positive number.
bool ParseSpeed(const std::string& text, double* speed) {
  if (text == "max") {
    *speed = 0.0;
    return true;
  }
  try {
    std::size_t used = 0;
    *speed = std::stod(text, &used);
    return used == text.size() && *speed > 0.0;
  } catch (const std::exception&) {
    return false;
  }
}

void PrintStats(const wsdf::replay::ReplayStats& s, double speed) {
  std::printf(
      "replay %s: UDP %llu read, %llu sent, %llu send errors, %llu malformed records; CAN %llu read, %llu "
      "sent, %llu send errors, %llu malformed lines; %.3f s of log in %.3f s (%.2fx, asked %s); late > "
      "threshold %llu, max lateness %.3f ms\n",
      s.stopped ? "stopped" : "done", static_cast<unsigned long long>(s.udp_datagrams),
      static_cast<unsigned long long>(s.udp_sent), static_cast<unsigned long long>(s.udp_send_errors),
      static_cast<unsigned long long>(s.pcap_malformed), static_cast<unsigned long long>(s.can_frames),
      static_cast<unsigned long long>(s.can_sent), static_cast<unsigned long long>(s.can_send_errors),
      static_cast<unsigned long long>(s.candump_errors), s.log_seconds, s.wall_seconds,
      s.wall_seconds > 0.0 ? s.log_seconds / s.wall_seconds : 0.0,
      speed > 0.0 ? std::to_string(speed).c_str() : "max", static_cast<unsigned long long>(s.late_events),
      static_cast<double>(s.max_lateness.count()) * 1e-6);
}

}  // namespace

int main(int argc, char** argv) {
  wsdf::replay::ReplayOptions options;
  std::string speed_text = "1";
  std::uint16_t msop_port = 0, difop_port = 0;
  std::string time_map_path;
  double late_ms = 5.0;
  CLI::App app{"Replay a RoboSense capture and a candump log to a daemon on loopback"};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-replay"));
  app.add_option("--pcap", options.pcap, "RoboSense capture (pcap/pcapng); its UDP datagrams are sent");
  app.add_option("--candump", options.candump, "candump log; its frames go to --can-target");
  app.add_option("--host", options.udp.host, "UDP destination address (loopback unless allowed)")
      ->capture_default_str();
  app.add_flag("--allow-non-loopback", options.udp.allow_non_loopback,
               "permit a non-loopback --host (a real robot network)");
  app.add_option("--msop-port", msop_port, "send the capture's port-6699 datagrams (MSOP) to this port");
  app.add_option("--difop-port", difop_port, "send the capture's port-7788 datagrams (DIFOP) to this port");
  app.add_option("--can-target", options.can_target, "unix:PATH (the daemon's test CAN input) or vcan0/can0");
  app.add_option("--speed", speed_text, "1 = real time, N = N times faster, max = as fast as possible")
      ->capture_default_str();
  app.add_option("--late-ms", late_ms, "a record sent this late after its deadline is counted as late")
      ->capture_default_str();
  app.add_option("--time-map", time_map_path,
                 "write the host CLOCK_REALTIME <-> log time map (JSON) here, for wsdf-retime-tum");
  CLI11_PARSE(app, argc, argv);
  if (!ParseSpeed(speed_text, &options.speed)) {
    std::cerr << "wsdf-replay: --speed must be 'max' or a positive number, not '" << speed_text << "'\n";
    return 2;
  }
  if (msop_port != 0) options.udp.port_map[6699] = msop_port;
  if (difop_port != 0) options.udp.port_map[7788] = difop_port;
  options.late_threshold = std::chrono::nanoseconds(static_cast<std::int64_t>(late_ms * 1e6));

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::string error;
  std::unique_ptr<wsdf::replay::ReplaySession> session =
      wsdf::replay::ReplaySession::Open(options, &g_stop, &error);
  if (!session) {
    std::cerr << "wsdf-replay: " << error << "\n";
    return 1;
  }
  const std::string read_error = session->Run();
  PrintStats(session->stats(), options.speed);
  if (!session->first_send_error().empty())
    std::cerr << "wsdf-replay: first send error: " << session->first_send_error() << "\n";
  if (!session->first_input_error().empty())
    std::cerr << "wsdf-replay: first malformed line: " << session->first_input_error() << "\n";
  if (!time_map_path.empty()) {
    if (options.speed <= 0.0) std::cerr << "wsdf-replay: note: at maximum speed the time map is not exact\n";
    if (!session->time_map().Write(time_map_path, &error)) {
      std::cerr << "wsdf-replay: " << error << "\n";
      return 1;
    }
  }
  if (!read_error.empty()) {
    std::cerr << "wsdf-replay: " << read_error << "\n";
    return 1;
  }
  return 0;
}
