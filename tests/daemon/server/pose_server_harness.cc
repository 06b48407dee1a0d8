#include "tests/daemon/server/pose_server_harness.h"

#include <stdlib.h>

namespace wsdf::daemon {
namespace {

std::filesystem::path MakeTempDirectory() {
  std::string pattern = (std::filesystem::temp_directory_path() / "wsdf-pose-server-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) return {};
  return pattern;
}

}  // namespace

PoseServerOptions PoseServerHarness::TestOptions() {
  PoseServerOptions options;
  options.unix_socket_path.clear();  // Filled in by the constructor when empty.
  options.tcp_port = 0;
  return options;
}

PoseServerHarness::PoseServerHarness(PoseServerOptions options)
    : directory_(MakeTempDirectory()), options_(std::move(options)) {
  if (options_.unix_socket_path.empty()) options_.unix_socket_path = (directory_ / "pose.sock").string();
  server_ = PoseServer::Create(io_, options_, &service_);
  start_error_ = server_->Start();
  thread_ = std::thread([this] {
    auto guard = boost::asio::make_work_guard(io_);
    io_.run();
  });
}

PoseServerHarness::~PoseServerHarness() {
  server_->Stop();
  // Let Stop's handler close the sessions, then end the loop.
  for (int i = 0; i < 200 && server_->Counters().clients_connected > 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  io_.stop();
  thread_.join();
  server_.reset();
  std::error_code ignored;
  std::filesystem::remove_all(directory_, ignored);
}

}  // namespace wsdf::daemon
