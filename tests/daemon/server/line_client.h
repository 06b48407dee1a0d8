#pragma once

#include <chrono>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace wsdf::daemon {

/// A blocking test client of the pose socket over plain POSIX sockets (independent of the server's
/// Asio code): connect, send a line, read '\n'-terminated lines with a timeout. Not thread-safe.
class LineClient {
 public:
  LineClient() = default;
  ~LineClient();
  LineClient(const LineClient&) = delete;
  LineClient& operator=(const LineClient&) = delete;

  bool ConnectUnix(const std::string& path, int receive_buffer_bytes = 0);
  bool ConnectTcp(unsigned short port);
  bool SendRaw(const std::string& bytes);
  bool SendLine(const std::string& line) { return SendRaw(line + "\n"); }
  /// The next line without '\n'; nullopt on timeout, EOF or error.
  std::optional<std::string> ReadLine(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  /// The next line parsed; a discarded json on timeout or EOF.
  nlohmann::json ReadJson(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  /// Sends `request` and returns the next object (skipping POSE objects when `skip_poses`).
  nlohmann::json Request(const nlohmann::json& request, bool skip_poses = true);
  /// True when the server closed the connection (EOF) within the timeout, after any pending lines.
  bool WaitForEof(std::chrono::milliseconds timeout = std::chrono::seconds(10));
  void Close();

 private:
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace wsdf::daemon
