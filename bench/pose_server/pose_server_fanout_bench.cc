// pose_server_fanout_bench: latency from PoseServer::PublishPose to a client's recv() of that pose, on a Unix
// socket, with 1 subscriber and with 100 subscribers plus one that subscribes and never reads. A timed
// program rather than Google Benchmark: the result is a latency distribution, not a throughput.
//   pose_server_fanout_bench [--poses 1000] [--rate-hz 100] [--clients 100]
// Prints one line per scenario: clients, poses, samples, p50/p99/max latency (µs), largest gap between
// consecutive poses at one client (ms), missing seq, clients dropped as slow.
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop
#include <nlohmann/json.hpp>

#include "daemon/server/pose_server.h"
#include "tests/daemon/server/fake_daemon_service.h"

namespace {

using namespace wsdf::daemon;
using Clock = std::chrono::steady_clock;

std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

int ConnectAndSubscribe(const std::string& path, int receive_buffer_bytes) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  if (receive_buffer_bytes > 0) {
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof(receive_buffer_bytes));
  }
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) return -1;
  const std::string request = "{\"request\":\"subscribe\"}\n";
  if (::send(fd, request.data(), request.size(), MSG_NOSIGNAL) < 0) return -1;
  return fd;
}

struct ClientState {
  int fd = -1;
  std::string buffer;
  std::uint64_t last_seq = 0;
  std::int64_t last_arrival_ns = 0;
};

struct Result {
  std::vector<double> latencies_us;
  double max_gap_ms = 0;
  std::uint64_t missing = 0;
};

/// Reads every client's lines on one thread with poll(); a POSE's latency is recv time − host_stamp_ns.
void ReadAll(std::vector<ClientState>& clients, std::uint64_t poses, const std::atomic<bool>& done,
             Result* out) {
  std::vector<pollfd> fds;
  for (const ClientState& c : clients) fds.push_back({c.fd, POLLIN, 0});
  std::size_t finished = 0;
  static char chunk[65536];
  while (finished < clients.size() && !(done && ::poll(fds.data(), fds.size(), 500) <= 0)) {
    if (::poll(fds.data(), fds.size(), 100) <= 0) continue;
    // Receive (and stamp) everything that is ready first, parse afterwards: the client's own JSON parsing
    // must not count as the server's latency.
    std::vector<std::pair<std::size_t, std::int64_t>> arrivals;
    for (std::size_t i = 0; i < clients.size(); ++i) {
      if ((fds[i].revents & POLLIN) == 0) continue;
      const ssize_t n = ::recv(fds[i].fd, chunk, sizeof(chunk), 0);
      if (n <= 0) {
        fds[i].fd = -1;
        continue;
      }
      clients[i].buffer.append(chunk, static_cast<std::size_t>(n));
      arrivals.emplace_back(i, NowNs());
    }
    for (const auto& [i, arrival_ns] : arrivals) {
      ClientState& c = clients[i];
      for (std::size_t nl; (nl = c.buffer.find('\n')) != std::string::npos;) {
        const nlohmann::json msg = nlohmann::json::parse(c.buffer.substr(0, nl), nullptr, false);
        c.buffer.erase(0, nl + 1);
        if (!msg.is_object() || msg.value("class", "") != "POSE") continue;
        const auto seq = msg["seq"].get<std::uint64_t>();
        out->latencies_us.push_back(
            static_cast<double>(arrival_ns - msg["host_stamp_ns"].get<std::int64_t>()) * 1e-3);
        if (c.last_seq != 0) {
          out->missing += seq - c.last_seq - 1;
          out->max_gap_ms =
              std::max(out->max_gap_ms, static_cast<double>(arrival_ns - c.last_arrival_ns) * 1e-6);
        }
        c.last_seq = seq;
        c.last_arrival_ns = arrival_ns;
        if (seq == poses) ++finished;
      }
    }
  }
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

void RunScenario(int readers, bool with_stalled, std::uint64_t poses, double rate_hz) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "wsdf-fanout-bench.sock";
  boost::asio::io_context io;
  FakeDaemonService service;
  PoseServerOptions options;
  options.unix_socket_path = path.string();
  options.tcp_enabled = false;
  const auto server = PoseServer::Create(io, options, &service);
  if (const std::string error = server->Start(); !error.empty()) {
    std::fprintf(stderr, "%s\n", error.c_str());
    std::exit(1);
  }
  std::thread io_thread([&] {
    auto guard = boost::asio::make_work_guard(io);
    io.run();
  });
  std::vector<ClientState> clients(static_cast<std::size_t>(readers));
  for (ClientState& c : clients) c.fd = ConnectAndSubscribe(path.string(), 0);
  const int stalled = with_stalled ? ConnectAndSubscribe(path.string(), 4096) : -1;
  while (server->Counters().requests < static_cast<std::uint64_t>(readers + (with_stalled ? 1 : 0))) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::atomic<bool> done{false};
  Result result;
  std::thread reader([&] { ReadAll(clients, poses, done, &result); });
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
  auto next = Clock::now();
  for (std::uint64_t seq = 1; seq <= poses; ++seq) {
    PoseMessage pose = SyntheticPose(seq);
    pose.host_stamp_ns = NowNs();
    server->PublishPose(pose);
    next += period;
    std::this_thread::sleep_until(next);
  }
  done = true;
  reader.join();
  const PoseServerCounters::Values counters = server->Counters();
  std::printf("| %d%s | %llu | %zu | %.0f | %.0f | %.0f | %.1f | %llu | %llu |\n", readers,
              with_stalled ? " + 1 stalled" : "", static_cast<unsigned long long>(poses),
              result.latencies_us.size(), Percentile(result.latencies_us, 0.5),
              Percentile(result.latencies_us, 0.99), Percentile(result.latencies_us, 1.0), result.max_gap_ms,
              static_cast<unsigned long long>(result.missing),
              static_cast<unsigned long long>(counters.clients_dropped_slow));
  server->Stop();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  io.stop();
  io_thread.join();
  for (ClientState& c : clients) ::close(c.fd);
  if (stalled >= 0) ::close(stalled);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pose_server_fanout_bench"};
  std::uint64_t poses = 1000;
  double rate_hz = 100;
  int clients = 100;
  app.add_option("--poses", poses)->check(CLI::Range(std::uint64_t{2}, std::uint64_t{1000000}));
  app.add_option("--rate-hz", rate_hz)->check(CLI::Range(1.0, 10000.0));
  app.add_option("--clients", clients)->check(CLI::Range(1, 1000));
  CLI11_PARSE(app, argc, argv);
  std::printf(
      "| subscribers | poses | samples | p50 µs | p99 µs | max µs | max gap ms | missing seq | dropped |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  RunScenario(1, false, poses, rate_hz);
  RunScenario(clients, true, poses, rate_hz);
  return 0;
}
