#pragma once

#include <cstdint>
#include <string_view>

#include "drivers/can/can_frame.h"

namespace wsdf::can {

/// Fault confinement state of the CAN controller, as reported by error frames.
enum class CanBusState {
  kErrorActive,   ///< Normal operation.
  kErrorWarning,  ///< An error counter reached the warning level (96).
  kErrorPassive,  ///< An error counter reached 128; the node may no longer signal errors actively.
  kBusOff,        ///< The controller left the bus (TX errors > 255) until restarted.
};

/// Name of a state for logs and status output ("error-active", "bus-off", ...).
std::string_view CanBusStateName(CanBusState state);

/// Counters of CanBusStatusTracker.
struct CanBusStatusStats {
  std::uint64_t error_frames = 0;          ///< Error frames seen.
  std::uint64_t bus_off = 0;               ///< Bus-off reports.
  std::uint64_t restarts = 0;              ///< Controller restarts reported.
  std::uint64_t controller_problems = 0;   ///< CAN_ERR_CRTL reports (warning/passive/overflow).
  std::uint64_t protocol_violations = 0;   ///< CAN_ERR_PROT reports.
  std::uint64_t bus_errors = 0;            ///< CAN_ERR_BUSERROR reports.
  std::uint64_t no_ack = 0;                ///< CAN_ERR_ACK reports.
  std::uint64_t lost_arbitration = 0;      ///< CAN_ERR_LOSTARB reports.
  std::uint64_t tx_timeouts = 0;           ///< CAN_ERR_TX_TIMEOUT reports.
  std::uint64_t controller_overflows = 0;  ///< CAN_ERR_CRTL RX/TX buffer overflows.
};

/// Follows the controller state through the kernel's error frames (<linux/can/error.h>: class bits in the
/// id, details in data[1] for controller problems). Not thread-safe.
class CanBusStatusTracker {
 public:
  /// Updates the state from an error frame; false (and nothing changed) for other frames.
  bool Update(const CanFrame& frame);

  CanBusState state() const { return state_; }
  const CanBusStatusStats& stats() const { return stats_; }

 private:
  void UpdateControllerState(std::uint8_t detail);

  CanBusState state_ = CanBusState::kErrorActive;
  CanBusStatusStats stats_;
};

}  // namespace wsdf::can
