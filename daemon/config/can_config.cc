#include "daemon/config/can_config.h"

#include "drivers/can/can_filter.h"

namespace wsdf {

std::string CanConfig::Validate() const {
  can::SocketCanOptions socket_options = EffectiveSocketOptions();
  // `unix:PATH` is the daemon's test-only CAN input (a socket path, not an interface name): only its filters
  // and buffer are checked here.
  if (socket_options.interface.starts_with("unix:")) socket_options.interface = "unix";
  if (std::string error = socket_options.Validate(); !error.empty()) return "socket: " + error;
  if (std::string error = map.Validate(); !error.empty()) return "messages: " + error;
  if (map.messages.empty()) return "messages: the map has no messages";
  if (std::string error = wheel_odometry.Validate(); !error.empty()) return "odometry: " + error;
  if (std::string error = integrator.Validate(); !error.empty()) return "odometry.integrator: " + error;
  return {};
}

can::SocketCanOptions CanConfig::EffectiveSocketOptions() const {
  can::SocketCanOptions options = socket;
  if (filter_mapped_ids) {
    for (const can::CanFilter& filter : can::FiltersForMap(map)) options.filters.push_back(filter);
  }
  return options;
}

}  // namespace wsdf
