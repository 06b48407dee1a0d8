#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "daemon/server/pose_server.h"
#include "tests/daemon/server/fake_daemon_service.h"

namespace wsdf::daemon {

/// A PoseServer on a Unix socket in a fresh temporary directory and on TCP 127.0.0.1 (a free port), with a
/// FakeDaemonService, its io_context running on a thread of its own. Stops and joins on destruction.
class PoseServerHarness {
 public:
  explicit PoseServerHarness(PoseServerOptions options = TestOptions());
  ~PoseServerHarness();

  static PoseServerOptions TestOptions();

  /// Start()'s error; empty when listening.
  const std::string& start_error() const { return start_error_; }
  const std::string& socket_path() const { return options_.unix_socket_path; }
  PoseServer& server() { return *server_; }
  FakeDaemonService& service() { return service_; }
  unsigned short tcp_port() const { return server_->tcp_port(); }
  /// Polls the counters until `predicate(values)` holds or 10 s pass.
  template <typename Predicate>
  bool WaitFor(Predicate predicate) const {
    for (int i = 0; i < 1000; ++i) {
      if (predicate(server_->Counters())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

 private:
  std::filesystem::path directory_;
  PoseServerOptions options_;
  FakeDaemonService service_;
  boost::asio::io_context io_;
  std::shared_ptr<PoseServer> server_;
  std::string start_error_;
  std::thread thread_;
};

}  // namespace wsdf::daemon
