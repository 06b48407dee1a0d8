#pragma once

#include <cstdint>
#include <vector>

#include "drivers/can/can_message_map.h"

namespace wsdf::can {

/// One CAN_RAW receive filter (`struct can_filter`): a frame passes when
/// `received_can_id & mask == can_id & mask`, where both words carry the CAN_EFF/RTR flag bits
/// (<linux/can.h>). `inverted` sets CAN_INV_FILTER (pass when it does not match).
struct CanFilter {
  std::uint32_t can_id = 0;  ///< Identifier plus flag bits to match.
  std::uint32_t mask = 0;    ///< Bits of the id word that must match.
  bool inverted = false;     ///< Pass frames that do not match.
};

/// One exact-match filter per mapped message: its id with the EFF flag as the map says, RTR frames rejected
/// (mask CAN_EFF_FLAG | CAN_RTR_FLAG | id mask, as ros2_socketcan does).
std::vector<CanFilter> FiltersForMap(const CanMessageMap& map);

}  // namespace wsdf::can
