#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/sensor_time.h"

namespace wsdf::replay {

/// How the host clock of a replay maps to the clock of the recording. A daemon stamps what it receives
/// with host CLOCK_REALTIME; the packet a replay sends at host time h was recorded at log time
///   log = log_t0 + (h - host_t0) · speed,
/// so a trajectory the daemon estimated during the replay is compared with the recording's reference (e.g.
/// the CSAIL relations) after HostToLog() on its stamps. A replay that falls behind its deadlines (a loaded
/// host) breaks that line, so the replay also records `samples`: (host CLOCK_REALTIME when sent, log stamp)
/// of every 10th datagram; with samples HostToLog interpolates between them (piecewise linear, exact to the
/// loopback latency even across a late stretch or at maximum speed), outside them it extrapolates at
/// `speed`. Value type.
struct ReplayTimeMap {
  std::int64_t host_t0_ns = 0;  ///< Host CLOCK_REALTIME at the deadline of the first record, ns since epoch.
  std::int64_t log_t0_ns = 0;   ///< Stamp of the first record in the recording, ns since epoch.
  double speed = 1.0;           ///< Log seconds per host second; > 0.
  /// (host ns, log ns) in send order; both non-decreasing. May be empty.
  std::vector<std::pair<std::int64_t, std::int64_t>> samples{};

  SensorTime HostToLog(SensorTime host) const;
  SensorTime LogToHost(SensorTime log) const;
  /// HostToLog for stamps in seconds since the epoch (TUM files).
  double HostToLogSeconds(double host_s) const;

  /// `{"host_t0_ns": ..., "log_t0_ns": ..., "speed": ..., "samples": [[host, log], ...]}` and a newline.
  std::string ToJson() const;
  /// Parses ToJson()'s form ("samples" optional; other keys are errors); nullopt with `*error` on malformed
  /// input or samples out of order.
  static std::optional<ReplayTimeMap> FromJson(const std::string& text, std::string* error);
  /// Writes ToJson() atomically; false with `*error` on failure.
  bool Write(const std::filesystem::path& path, std::string* error) const;
  /// Reads and parses a file; nullopt with `*error` on failure.
  static std::optional<ReplayTimeMap> Read(const std::filesystem::path& path, std::string* error);
};

}  // namespace wsdf::replay
