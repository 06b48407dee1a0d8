// The real wsdf-slamd process: this test plays systemd's NOTIFY_SOCKET server (an AF_UNIX datagram
// socket), feeds the daemon a synthesised recording on loopback, and checks READY=1, STATUS=, WATCHDOG=1,
// STOPPING=1, the exit code and the map saved at SIGTERM; plus --check-config on good and bad files.
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/daemon/runtime/loopback_sender.h"
#include "tests/daemon/runtime/test_recording.h"

namespace wsdf::runtime {
namespace {

const std::string kDaemon = std::string(WSDF_BINARY_DIR) + "/daemon/main/wsdf-slamd";

/// Runs the daemon with `args` and the environment additions (stderr to `stderr_file` when given); returns
/// its pid.
pid_t Spawn(const std::vector<std::string>& args, const std::vector<std::string>& env,
            const std::string& stderr_file = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    if (!stderr_file.empty()) {
      if (std::FILE* f = std::freopen(stderr_file.c_str(), "w", stderr); f == nullptr) _exit(126);
    }
    for (const std::string& e : env) putenv(const_cast<char*>(e.c_str()));
    setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
    std::vector<char*> argv{const_cast<char*>(kDaemon.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(kDaemon.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

int ExitCode(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int RunToExit(const std::vector<std::string>& args) { return ExitCode(Spawn(args, {})); }

class NotifySocket {
 public:
  explicit NotifySocket(const std::filesystem::path& path) : path_(path) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
    bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address));
    timeval timeout{0, 100000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  }
  ~NotifySocket() { close(fd_); }
  /// Receives until a message contains `wanted` or `timeout` passes; every message is kept in messages().
  bool WaitFor(const std::string& wanted, std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      char buffer[4096];
      const ssize_t n = recv(fd_, buffer, sizeof(buffer), 0);
      if (n <= 0) continue;
      messages_.emplace_back(buffer, static_cast<std::size_t>(n));
      if (messages_.back().find(wanted) != std::string::npos) return true;
    }
    return false;
  }
  std::size_t Count(const std::string& prefix) const {
    std::size_t count = 0;
    for (const std::string& m : messages_) count += m.starts_with(prefix) ? 1u : 0u;
    return count;
  }
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::vector<std::string> messages_;
};

class DaemonProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::TestDirectory("slamd");
    config_ = dir_ / "wsdf-slamd.yaml";
    std::ofstream(config_)
        << "state: {directory: " << (dir_ / "state").string() << "}\n"
        << "lidar: {bind_address: 127.0.0.1, msop_port: " << test::TestPort(2)
        << ", difop_port: " << test::TestPort(3) << "}\n"
        << "projection: {mode: ring_selection, rings: [7, 8], beams: 720, max_range_m: 81.0}\n"
        << "can: {config_file: " << WSDF_SOURCE_DIR
        << "/config/can/example.yaml, interface: 'unix:" << (dir_ / "can.sock").string() << "'}\n"
        << "pose_server: {unix_socket_path: " << (dir_ / "pose.sock").string() << ", tcp_port: 0}\n"
        << "runtime: {status_interval_s: 1.0}\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path dir_, config_;
};

TEST_F(DaemonProcessTest, NotifiesSystemdAndSavesTheMapOnSigterm) {
  test::TestRecording recording;
  test::LoopbackSender sender;
  std::string error;
  ASSERT_TRUE(recording.Make(dir_, 20, &error)) << error;
  ASSERT_TRUE(sender.Load(recording.pcap, recording.candump, &error)) << error;
  NotifySocket notify(dir_ / "notify.sock");
  const pid_t pid = Spawn({"--config", config_.string()},
                          {"NOTIFY_SOCKET=" + (dir_ / "notify.sock").string(), "WATCHDOG_USEC=400000"});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(notify.WaitFor("STATUS=starting", std::chrono::seconds(20)));
  std::thread replay(
      [&] { sender.Send(1.0, test::TestPort(2), test::TestPort(3), (dir_ / "can.sock").string()); });
  const bool ready = notify.WaitFor("READY=1", std::chrono::seconds(20));
  replay.join();
  EXPECT_TRUE(ready);
  EXPECT_TRUE(notify.WaitFor("WATCHDOG=1", std::chrono::seconds(5)));
  EXPECT_TRUE(notify.WaitFor("STATUS=tracking", std::chrono::seconds(10)));
  kill(pid, SIGTERM);
  EXPECT_TRUE(notify.WaitFor("STOPPING=1", std::chrono::seconds(10)));
  EXPECT_EQ(ExitCode(pid), 0);
  EXPECT_GE(notify.Count("WATCHDOG=1"), 2u);  // Every 0.2 s while the pipeline ran.
  for (const char* file : {"last.pgm", "last.yaml", "last.png", "last.tum"})
    EXPECT_TRUE(std::filesystem::exists(dir_ / "state" / file)) << file;
  std::ifstream tum(dir_ / "state" / "last.tum");
  std::size_t poses = 0;
  for (std::string line; std::getline(tum, line);) poses += line.empty() || line[0] == '#' ? 0u : 1u;
  EXPECT_GE(poses, 30u);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "pose.sock"));  // Removed at exit.
}

TEST_F(DaemonProcessTest, CheckConfigAcceptsTheShippedFileAndRejectsABadOne) {
  EXPECT_EQ(
      RunToExit({"--config", std::string(WSDF_SOURCE_DIR) + "/config/wsdf-slamd.yaml", "--check-config"}), 0);
  EXPECT_EQ(RunToExit({"--version"}), 0);
  std::ofstream(dir_ / "bad.yaml") << "runtime: {front_end_priority: 120}\n";
  EXPECT_EQ(RunToExit({"--config", (dir_ / "bad.yaml").string(), "--check-config"}), 2);
  EXPECT_EQ(RunToExit({"--config", (dir_ / "missing.yaml").string()}), 2);
}

TEST_F(DaemonProcessTest, UnderJournaldLinesCarrySyslogPrioritiesAndNoTimestamps) {
  std::ofstream(dir_ / "bad.yaml") << "lidar: {msop_port: -1}\n";
  const std::string err = (dir_ / "stderr.txt").string();
  EXPECT_EQ(ExitCode(Spawn({"--config", (dir_ / "bad.yaml").string()}, {"JOURNAL_STREAM=8:1234"}, err)), 2);
  std::ifstream in(err);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_TRUE(line.starts_with("<2>config: ")) << line;  // critical = LOG_CRIT, no timestamp, no colour codes
  EXPECT_NE(line.find("lidar.msop_port"), std::string::npos) << line;
  EXPECT_EQ(line.find('\x1b'), std::string::npos);
}

}  // namespace
}  // namespace wsdf::runtime
