#include "drivers/can/can_bus_status.h"

#include <linux/can/error.h>

namespace wsdf::can {

std::string_view CanBusStateName(CanBusState state) {
  switch (state) {
    case CanBusState::kErrorActive:
      return "error-active";
    case CanBusState::kErrorWarning:
      return "error-warning";
    case CanBusState::kErrorPassive:
      return "error-passive";
    case CanBusState::kBusOff:
      return "bus-off";
  }
  return "unknown";
}

bool CanBusStatusTracker::Update(const CanFrame& frame) {
  if (!frame.error) return false;
  ++stats_.error_frames;
  const std::uint32_t error_class = frame.id;
  if ((error_class & CAN_ERR_TX_TIMEOUT) != 0) ++stats_.tx_timeouts;
  if ((error_class & CAN_ERR_LOSTARB) != 0) ++stats_.lost_arbitration;
  if ((error_class & CAN_ERR_PROT) != 0) ++stats_.protocol_violations;
  if ((error_class & CAN_ERR_ACK) != 0) ++stats_.no_ack;
  if ((error_class & CAN_ERR_BUSERROR) != 0) ++stats_.bus_errors;
  if ((error_class & CAN_ERR_CRTL) != 0) {
    ++stats_.controller_problems;
    UpdateControllerState(frame.length > 1 ? frame.data[1] : 0);
  }
  if ((error_class & CAN_ERR_RESTARTED) != 0) {
    ++stats_.restarts;
    state_ = CanBusState::kErrorActive;
  }
  if ((error_class & CAN_ERR_BUSOFF) != 0) {
    ++stats_.bus_off;
    state_ = CanBusState::kBusOff;
  }
  return true;
}

void CanBusStatusTracker::UpdateControllerState(std::uint8_t detail) {
  if ((detail & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) != 0) ++stats_.controller_overflows;
  if ((detail & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
    state_ = CanBusState::kErrorPassive;
  } else if ((detail & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0) {
    state_ = CanBusState::kErrorWarning;
  } else if ((detail & CAN_ERR_CRTL_ACTIVE) != 0) {
    state_ = CanBusState::kErrorActive;
  }
}

}  // namespace wsdf::can
