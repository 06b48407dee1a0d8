#include "daemon/runtime/time_ordering_stage.h"

namespace wsdf::runtime {

bool TimeOrderingStage::Accept(SensorTime stamp) {
  if (newest_ && stamp == *newest_ && equal_ == EqualStamps::kDuplicate) {
    ++stats_.duplicates;
    return false;
  }
  if (newest_ && stamp < *newest_) {
    ++stats_.out_of_order;
    return false;
  }
  newest_ = stamp;
  ++stats_.accepted;
  return true;
}

}  // namespace wsdf::runtime
