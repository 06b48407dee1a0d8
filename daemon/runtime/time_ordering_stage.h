#pragma once

#include <cstdint>
#include <optional>

#include "core/common/sensor_time.h"

namespace wsdf::runtime {

/// Counters of a TimeOrderingStage. Every stamp is counted in exactly one of them.
struct TimeOrderingStats {
  std::uint64_t accepted = 0;
  std::uint64_t out_of_order = 0;  ///< Older than the newest accepted stamp, dropped.
  std::uint64_t duplicates = 0;    ///< Equal to the newest accepted stamp, dropped.
};

/// Keeps one measurement stream increasing in time: a stamp older than (or, by default, equal to) the newest
/// accepted one is dropped and counted (a replayed or reordered datagram, a clock step back). Pure; not
/// thread-safe (one per stream, on the consuming thread).
class TimeOrderingStage {
 public:
  /// What an equal stamp is. kAccept for a stream whose items may share a stamp: CAN frames of different
  /// messages received (or logged) in the same tick.
  enum class EqualStamps { kDuplicate, kAccept };
  explicit TimeOrderingStage(EqualStamps equal = EqualStamps::kDuplicate) : equal_(equal) {}

  /// True when `stamp` is newer than every stamp accepted before (it becomes the newest).
  bool Accept(SensorTime stamp);

  std::optional<SensorTime> newest() const { return newest_; }
  const TimeOrderingStats& stats() const { return stats_; }

 private:
  EqualStamps equal_;
  std::optional<SensorTime> newest_;
  TimeOrderingStats stats_;
};

}  // namespace wsdf::runtime
