#include "daemon/runtime/odometry_wait_buffer.h"

#include <cassert>
#include <utility>

namespace wsdf::runtime {

OdometryWaitBuffer::OdometryWaitBuffer(std::size_t capacity, Clock::duration max_wait)
    : slots_(capacity), max_wait_(max_wait) {
  assert(capacity > 0);
}

void OdometryWaitBuffer::Push(SensorEvent* event, SensorTime needed_until, Clock::time_point now) {
  assert(size_ < slots_.size());
  ++stats_.frames;
  Slot& slot = slots_[(head_ + size_) % slots_.size()];
  std::swap(slot.event, *event);
  slot.needed_until = needed_until;
  slot.arrived = now;
  ++size_;
}

bool OdometryWaitBuffer::PopReady(const CoversFn& covers, Clock::time_point now, SensorEvent* out) {
  if (size_ == 0) return false;
  Slot& slot = slots_[head_];
  if (covers(slot.needed_until)) {
    ++stats_.released_covered;
  } else if (size_ == slots_.size()) {
    ++stats_.released_overflow;
  } else if (now - slot.arrived >= max_wait_) {
    ++stats_.released_timeout;
  } else {
    return false;
  }
  PopInto(out);
  return true;
}

bool OdometryWaitBuffer::Flush(SensorEvent* out) {
  if (size_ == 0) return false;
  ++stats_.released_flush;
  PopInto(out);
  return true;
}

void OdometryWaitBuffer::PopInto(SensorEvent* out) {
  std::swap(*out, slots_[head_].event);
  head_ = (head_ + 1) % slots_.size();
  --size_;
}

}  // namespace wsdf::runtime
