#include "drivers/can/can_filter.h"

#include <linux/can.h>

namespace wsdf::can {

std::vector<CanFilter> FiltersForMap(const CanMessageMap& map) {
  std::vector<CanFilter> filters;
  filters.reserve(map.messages.size());
  for (const CanMessageSpec& message : map.messages) {
    CanFilter filter;
    filter.can_id = message.extended ? (message.id | CAN_EFF_FLAG) : message.id;
    filter.mask = CAN_EFF_FLAG | CAN_RTR_FLAG | (message.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    filters.push_back(filter);
  }
  return filters;
}

}  // namespace wsdf::can
