#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/sensor_time.h"

namespace wsdf::replay {

/// How the host clock of a replay maps to the clock of the recording. A daemon stamps what it receives
/// with host CLOCK_REALTIME; the packet a replay sends at host time h was recorded at log time
///   log = log_t0 + (h - host_t0) · speed,
/// so a trajectory the daemon estimated during the replay is compared with the recording's reference (e.g.
/// the CSAIL relations) after HostToLog() on its stamps. Exact to the loopback latency times the speed while
/// the replay keeps its deadlines (see ReplayStats::late_events); meaningless at maximum speed. Value type.
struct ReplayTimeMap {
  std::int64_t host_t0_ns = 0;  ///< Host CLOCK_REALTIME at the deadline of the first record, ns since epoch.
  std::int64_t log_t0_ns = 0;   ///< Stamp of the first record in the recording, ns since epoch.
  double speed = 1.0;           ///< Log seconds per host second; > 0.

  SensorTime HostToLog(SensorTime host) const;
  SensorTime LogToHost(SensorTime log) const;
  /// HostToLog for stamps in seconds since the epoch (TUM files).
  double HostToLogSeconds(double host_s) const;

  /// `{"host_t0_ns": ..., "log_t0_ns": ..., "speed": ...}` and a newline.
  std::string ToJson() const;
  /// Parses ToJson()'s form (other keys are errors); nullopt with `*error` on malformed input.
  static std::optional<ReplayTimeMap> FromJson(const std::string& text, std::string* error);
  /// Writes ToJson() atomically; false with `*error` on failure.
  bool Write(const std::filesystem::path& path, std::string* error) const;
  /// Reads and parses a file; nullopt with `*error` on failure.
  static std::optional<ReplayTimeMap> Read(const std::filesystem::path& path, std::string* error);
};

}  // namespace wsdf::replay
