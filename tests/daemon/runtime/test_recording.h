#pragma once

#include <filesystem>
#include <string>

namespace wsdf::runtime::test {

/// A short RS-16 + CAN recording synthesised from the real CSAIL log into `dir` (scans 55..74: the robot
/// turns and drives ~1.5 m), as tests/tools/synth does. Test helper; false with `*error` on failure.
struct TestRecording {
  std::filesystem::path pcap;
  std::filesystem::path candump;
  bool Make(const std::filesystem::path& dir, std::size_t scans, std::string* error);
};

/// A fresh temporary directory named after the running test (removed by the caller).
std::filesystem::path TestDirectory(const std::string& tag);

/// Two free-looking UDP ports (MSOP, DIFOP) derived from the process id, so that concurrent test
/// processes do not collide.
std::uint16_t TestPort(int index);

}  // namespace wsdf::runtime::test
