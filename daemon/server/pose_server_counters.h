#pragma once

#include <atomic>
#include <cstdint>

#include <nlohmann/json.hpp>

namespace wsdf::daemon {

/// What the pose server counts, for the daemon's status and the tests. The server's own threads write
/// the atomics; `Snapshot()` and `ToJson()` may be called from any thread.
struct PoseServerCounters {
  /// A plain copy of the counters at one moment (each read relaxed; not one atomic snapshot).
  struct Values {
    std::uint64_t clients_connected = 0;       ///< Gauge: sessions open now.
    std::uint64_t clients_accepted = 0;        ///< Sessions opened since start.
    std::uint64_t clients_rejected = 0;        ///< Connections refused over max_clients.
    std::uint64_t clients_dropped_slow = 0;    ///< Sessions closed because their write buffer overflowed.
    std::uint64_t requests = 0;                ///< Request lines received (well formed or not).
    std::uint64_t requests_malformed = 0;      ///< Not JSON, not an object, no `request`, bad arguments.
    std::uint64_t requests_unknown = 0;        ///< A `request` name the server does not know.
    std::uint64_t request_lines_too_long = 0;  ///< Lines over max_request_line_bytes (discarded).
    std::uint64_t poses_published = 0;         ///< PublishPose calls.
    std::uint64_t poses_sent = 0;              ///< POSE lines queued to subscribers (sum over clients).
    std::uint64_t poses_superseded = 0;        ///< Poses a rate-limited subscriber skipped (latest wins).
    std::uint64_t bytes_sent = 0;              ///< Bytes the kernel accepted, all clients.
    std::uint64_t accept_errors = 0;           ///< accept() failures (e.g. out of file descriptors).
  };

  std::atomic<std::uint64_t> clients_connected{0};
  std::atomic<std::uint64_t> clients_accepted{0};
  std::atomic<std::uint64_t> clients_rejected{0};
  std::atomic<std::uint64_t> clients_dropped_slow{0};
  std::atomic<std::uint64_t> requests{0};
  std::atomic<std::uint64_t> requests_malformed{0};
  std::atomic<std::uint64_t> requests_unknown{0};
  std::atomic<std::uint64_t> request_lines_too_long{0};
  std::atomic<std::uint64_t> poses_published{0};
  std::atomic<std::uint64_t> poses_sent{0};
  std::atomic<std::uint64_t> poses_superseded{0};
  std::atomic<std::uint64_t> bytes_sent{0};
  std::atomic<std::uint64_t> accept_errors{0};

  Values Snapshot() const;
  nlohmann::json ToJson() const;
};

}  // namespace wsdf::daemon
