// Black-box tests of wsdf-ctl and of real clients (Python, socat) against pose_server_fixture: a real
// PoseServer publishing synthetic poses at 50 Hz.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/tools/ctl/child_process.h"

namespace wsdf::testing {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class WsdfCtlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (std::filesystem::temp_directory_path() / "wsdf-ctl-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    directory_ = pattern;
    socket_path_ = (directory_ / "pose.sock").string();
    fixture_ =
        std::make_unique<ChildProcess>(std::vector<std::string>{WSDF_FIXTURE_PATH, "--socket", socket_path_});
    const std::optional<std::string> ready = fixture_->ReadLine();
    ASSERT_TRUE(ready && ready->rfind("READY ", 0) == 0) << ready.value_or("<nothing>");
    tcp_port_ = std::stoi(ready->substr(6));
  }
  void TearDown() override {
    fixture_.reset();
    std::filesystem::remove_all(directory_);
  }

  /// Runs wsdf-ctl on the fixture's Unix socket with `arguments`; returns the exit code.
  int Ctl(const std::string& arguments, std::string* output, std::string* error_output = nullptr) {
    return RunShell(std::string(WSDF_CTL_PATH) + " --socket " + socket_path_ + " " + arguments, output,
                    error_output);
  }

  std::filesystem::path directory_;
  std::string socket_path_;
  int tcp_port_ = 0;
  std::unique_ptr<ChildProcess> fixture_;
};

TEST_F(WsdfCtlTest, PosePrintsOnePoseObject) {
  std::string output;
  ASSERT_EQ(Ctl("pose", &output), 0);
  const json pose = json::parse(output);
  EXPECT_EQ(pose["class"], "POSE");
  EXPECT_GE(pose["seq"].get<int>(), 1);
}

TEST_F(WsdfCtlTest, StatusAndTcp) {
  std::string output;
  ASSERT_EQ(Ctl("status", &output), 0);
  EXPECT_EQ(json::parse(output)["class"], "STATUS");
  const std::string tcp =
      std::string(WSDF_CTL_PATH) + " --tcp 127.0.0.1:" + std::to_string(tcp_port_) + " pose";
  ASSERT_EQ(RunShell(tcp, &output), 0);
  EXPECT_EQ(json::parse(output)["class"], "POSE");
}

TEST_F(WsdfCtlTest, SubscribePrintsConsecutivePoses) {
  std::string output;
  ASSERT_EQ(Ctl("subscribe --count 5", &output), 0);
  const std::vector<std::string> lines = Lines(output);
  ASSERT_EQ(lines.size(), 5u);
  const int first = json::parse(lines[0])["seq"].get<int>();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(json::parse(lines[static_cast<std::size_t>(i)])["seq"], first + i);
}

TEST_F(WsdfCtlTest, SubscribeTumPrintsEightNumbersPerLine) {
  std::string output;
  ASSERT_EQ(Ctl("subscribe --count 3 --tum", &output), 0);
  const std::vector<std::string> lines = Lines(output);
  ASSERT_EQ(lines.size(), 3u);
  for (const std::string& line : lines) {
    std::istringstream in(line);
    std::vector<double> values;
    for (double v = 0; in >> v;) values.push_back(v);
    ASSERT_EQ(values.size(), 8u) << line;
    // SyntheticPose(seq): stamp 1.7e9 + 0.1 seq s, x = 0.1 seq, yaw = 0.01 seq.
    const double seq = std::round((values[0] - 1.7e9) / 0.1);
    EXPECT_NEAR(values[1], 0.1 * seq, 1e-6) << line;
    EXPECT_EQ(values[3], 0.0);
    EXPECT_NEAR(values[6], std::sin(0.005 * seq), 1e-8) << line;
    EXPECT_NEAR(values[7], std::cos(0.005 * seq), 1e-8) << line;
  }
}

TEST_F(WsdfCtlTest, SaveMapExitCodes) {
  std::string output, errors;
  ASSERT_EQ(Ctl("save-map lab_1", &output), 0);
  EXPECT_EQ(json::parse(output)["class"], "SAVE_MAP");
  EXPECT_EQ(Ctl("save-map ../x", &output, &errors), 1);
  EXPECT_THAT(errors, HasSubstr("invalid_argument"));
  EXPECT_EQ(Ctl("save-map /etc/passwd", &output), 1);
  EXPECT_EQ(Ctl("save-map fail_disk", &output, &errors), 1);
  EXPECT_THAT(errors, HasSubstr("disk full"));
}

TEST_F(WsdfCtlTest, RelocaliseAndSetPose) {
  std::string output;
  ASSERT_EQ(Ctl("relocalise", &output), 0);
  EXPECT_EQ(json::parse(output)["class"], "RELOCALISE");
  ASSERT_EQ(Ctl("set-pose 1.5 2 0.25", &output), 0);
  EXPECT_EQ(json::parse(output)["x"], 1.5);
  ASSERT_EQ(Ctl("set-pose -- -1.5 -2 -0.25", &output), 0);
  EXPECT_EQ(json::parse(output)["yaw"], -0.25);
}

TEST_F(WsdfCtlTest, UsageErrorsExitWithTwo) {
  std::string output;
  EXPECT_EQ(Ctl("", &output), 2);
  EXPECT_EQ(Ctl("set-pose 1 2", &output), 2);
  EXPECT_EQ(Ctl("fly", &output), 2);
  EXPECT_EQ(RunShell(std::string(WSDF_CTL_PATH) + " --tcp nonsense pose", &output), 2);
}

TEST_F(WsdfCtlTest, CannotConnectExitsWithThree) {
  std::string output;
  EXPECT_EQ(
      RunShell(std::string(WSDF_CTL_PATH) + " --socket " + (directory_ / "none.sock").string() + " pose",
               &output),
      3);
  // Port 1 on loopback: nothing listens there (connection refused).
  EXPECT_EQ(RunShell(std::string(WSDF_CTL_PATH) + " --tcp 127.0.0.1:1 pose", &output), 3);
}

TEST_F(WsdfCtlTest, ASilentServerTimesOutWithFour) {
  // A socket that listens but never answers (the connection sits in its backlog).
  const std::string path = (directory_ / "silent.sock").string();
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0);
  ASSERT_EQ(::listen(fd, 4), 0);
  std::string output, errors;
  EXPECT_EQ(
      RunShell(std::string(WSDF_CTL_PATH) + " --timeout-s 0.3 --socket " + path + " pose", &output, &errors),
      4);
  EXPECT_THAT(errors, HasSubstr("no banner"));
  ::close(fd);
}

TEST_F(WsdfCtlTest, PythonStandardLibraryClient) {
  if (std::system("python3 --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3 is not installed";
  std::string output, errors;
  const int code = RunShell(
      "python3 " WSDF_PYTHON_CLIENT " " + socket_path_ + " " + std::to_string(tcp_port_), &output, &errors);
  EXPECT_EQ(code, 0) << output << errors;
  EXPECT_THAT(output, HasSubstr("OK"));
}

TEST_F(WsdfCtlTest, SocatSendsJsonLines) {
  if (std::system("socat -V >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "socat is not installed (scripts/install-deps.sh installs it)";
  }
  std::string output;
  const std::string command =
      "printf '%s\\n' '{\"request\":\"get_pose\",\"id\":5}' '{garbage' "
      "'{\"request\":\"status\",\"id\":6}' | socat -t 2 - UNIX-CONNECT:" +
      socket_path_;
  ASSERT_EQ(RunShell(command, &output), 0);
  std::vector<std::string> classes;
  for (const std::string& line : Lines(output))
    classes.push_back(json::parse(line)["class"].get<std::string>());
  EXPECT_THAT(classes, ::testing::ElementsAre("VERSION", "POSE", "ERROR", "STATUS"));
}

}  // namespace
}  // namespace wsdf::testing
