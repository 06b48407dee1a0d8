#include "tests/daemon/runtime/test_recording.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include "tools/synth/recording_synthesis.h"

namespace wsdf::runtime::test {

bool TestRecording::Make(const std::filesystem::path& dir, std::size_t scans, std::string* error) {
  synth::SynthesisRequest request;
  request.carmen_log = std::filesystem::path(WSDF_TEST_DATA_DIR) / "carmen/mit-csail.clf";
  request.pcap = pcap = dir / "synth.pcap";
  request.candump = candump = dir / "synth.log";
  request.can_map = std::filesystem::path(WSDF_SOURCE_DIR) / "config/can/example.yaml";
  request.first_scan = 55;
  request.max_scans = scans;
  synth::SynthesisReport report;
  return synth::SynthesiseRecording(request, &report, error);
}

std::filesystem::path TestDirectory(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("wsdf_" + tag + "_" + std::to_string(getpid()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::uint16_t TestPort(int index) {
  return static_cast<std::uint16_t>(20000 + (getpid() % 10000) * 4 + index);
}

}  // namespace wsdf::runtime::test
