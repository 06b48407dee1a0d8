#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "tools/synth/can_recording_synthesiser.h"
#include "tools/synth/rs16_recording_synthesiser.h"

namespace wsdf::synth {

/// What wsdf-synth-recording does, as a request.
struct SynthesisRequest {
  std::filesystem::path carmen_log;  ///< Input CARMEN log (plain or gzip).
  std::filesystem::path pcap;        ///< Output RS-16 capture.
  std::filesystem::path candump;     ///< Output candump log.
  std::filesystem::path can_map;     ///< CAN configuration (config/can/*.yaml).
  std::size_t first_scan = 0;        ///< Skip this many scans at the start of the log.
  std::size_t max_scans = 0;         ///< Then use at most this many scans (0 = all).
  Rs16SynthOptions lidar;            ///< LiDAR synthesis.
  CanSynthOptions can;               ///< CAN synthesis.

  /// Empty when valid (paths given, options valid), otherwise what is wrong.
  std::string Validate() const;
};

/// What SynthesiseRecording() did.
struct SynthesisReport {
  std::size_t scans_used = 0;
  Rs16SynthStats lidar;
  CanSynthStats can;
  std::size_t skipped_odometry_intervals = 0;  ///< Scan pairs whose stamps do not increase.
};

/// Reads the log and the CAN map, writes the capture and the candump log, each atomically (a temporary file
/// in the same directory renamed over the target; on failure the target is left as it was). Returns false
/// with `*error` for unreadable or malformed input (missing file, bad log line, bad map, no odometry) and
/// for write failures; never throws. Thread-safe for distinct outputs.
bool SynthesiseRecording(const SynthesisRequest& request, SynthesisReport* report, std::string* error);

}  // namespace wsdf::synth
