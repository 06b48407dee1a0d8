// pose_server_fixture: a PoseServer with a FakeDaemonService that publishes synthetic poses, for the
// black-box tests of wsdf-ctl and of real clients (Python, socat). Prints "READY <tcp_port>" on stdout once
// listening; stops on SIGTERM / SIGINT.
//   pose_server_fixture --socket PATH [--rate-hz 50] [--count 0] [--max-clients 128]
#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#include <boost/asio/signal_set.hpp>
#pragma GCC diagnostic pop

#include "daemon/server/pose_server.h"
#include "tests/daemon/server/fake_daemon_service.h"

int main(int argc, char** argv) {
  using namespace wsdf::daemon;
  CLI::App app{"pose_server_fixture"};
  PoseServerOptions options;
  options.tcp_port = 0;
  double rate_hz = 50.0;
  std::uint64_t count = 0;
  app.add_option("--socket", options.unix_socket_path)->required();
  app.add_option("--rate-hz", rate_hz)->check(CLI::Range(0.1, 10000.0));
  app.add_option("--count", count, "Poses to publish; 0 = until stopped");
  app.add_option("--max-clients", options.max_clients);
  CLI11_PARSE(app, argc, argv);

  boost::asio::io_context io;
  FakeDaemonService service;
  const auto server = PoseServer::Create(io, options, &service);
  if (const std::string error = server->Start(); !error.empty()) {
    std::cerr << error << "\n";
    return 1;
  }
  service.SetLatestPose(SyntheticPose(1));  // `wsdf-ctl pose` right after READY finds a pose.
  std::cout << "READY " << server->tcp_port() << std::endl;

  std::atomic<bool> running{true};
  std::thread publisher([&] {
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);
    auto next = std::chrono::steady_clock::now();
    for (std::uint64_t seq = 1; running && (count == 0 || seq <= count); ++seq) {
      const PoseMessage pose = SyntheticPose(seq);
      service.SetLatestPose(pose);
      server->PublishPose(pose);
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
  });
  boost::asio::signal_set signals(io, SIGTERM, SIGINT);
  signals.async_wait([&](const boost::system::error_code&, int) {
    running = false;
    server->Stop();
    io.stop();
  });
  io.run();
  publisher.join();
  return 0;
}
