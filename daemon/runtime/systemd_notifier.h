#pragma once

#include <chrono>
#include <optional>
#include <string>

namespace wsdf::runtime {

/// The daemon's side of the systemd notify protocol (sd_notify(3) from libsystemd): READY=1, STATUS=,
/// WATCHDOG=1, STOPPING=1 to $NOTIFY_SOCKET. Without $NOTIFY_SOCKET (not started by systemd) every call
/// does nothing. Thread-safe (sd_notify opens a socket per call).
class SystemdNotifier {
 public:
  /// Reads $WATCHDOG_USEC / $WATCHDOG_PID once (sd_watchdog_enabled).
  SystemdNotifier();

  void Ready() const;
  void Status(const std::string& line) const;
  void Watchdog() const;
  void Stopping() const;

  /// How often to send WATCHDOG=1: half of WATCHDOG_USEC; nullopt when the watchdog is off.
  std::optional<std::chrono::microseconds> watchdog_interval() const { return watchdog_interval_; }
  /// True when $NOTIFY_SOCKET is set.
  bool enabled() const { return enabled_; }

 private:
  void Send(const std::string& state) const;

  bool enabled_ = false;
  std::optional<std::chrono::microseconds> watchdog_interval_;
};

}  // namespace wsdf::runtime
