#include "daemon/runtime/systemd_notifier.h"

#include <systemd/sd-daemon.h>

#include <cstdint>
#include <cstdlib>

namespace wsdf::runtime {

SystemdNotifier::SystemdNotifier() {
  enabled_ = std::getenv("NOTIFY_SOCKET") != nullptr;
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0 && usec > 0)
    watchdog_interval_ = std::chrono::microseconds(static_cast<std::int64_t>(usec / 2));
}

void SystemdNotifier::Send(const std::string& state) const {
  if (enabled_) sd_notify(0, state.c_str());
}

void SystemdNotifier::Ready() const { Send("READY=1"); }
void SystemdNotifier::Status(const std::string& line) const { Send("STATUS=" + line); }
void SystemdNotifier::Watchdog() const { Send("WATCHDOG=1"); }
void SystemdNotifier::Stopping() const { Send("STOPPING=1"); }

}  // namespace wsdf::runtime
