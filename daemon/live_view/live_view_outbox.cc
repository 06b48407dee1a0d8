#include "daemon/live_view/live_view_outbox.h"

#include <algorithm>
#include <utility>

namespace wsdf::daemon {

bool LiveViewOutbox::PushControl(OutgoingFrame frame) {
  const std::size_t bytes = frame.size();
  if (control_bytes_ + bytes > max_control_bytes_) return false;
  control_bytes_ += bytes;
  control_.push_back(std::move(frame));
  return true;
}

void LiveViewOutbox::OfferLatest(std::uint64_t key, OutgoingFrame frame) {
  for (Slot& slot : latest_) {
    if (slot.key == key) {
      slot.frame = std::move(frame);
      ++replaced_;
      return;
    }
  }
  latest_.push_back(Slot{key, std::move(frame)});
}

void LiveViewOutbox::RemoveGroup(std::uint64_t group, std::uint64_t key_divisor) {
  std::erase_if(latest_, [&](const Slot& slot) { return slot.key / key_divisor == group; });
}

std::optional<OutgoingFrame> LiveViewOutbox::Next() {
  if (!control_.empty()) {
    OutgoingFrame frame = std::move(control_.front());
    control_.pop_front();
    control_bytes_ -= frame.size();
    return frame;
  }
  if (latest_.empty()) return std::nullopt;
  OutgoingFrame frame = std::move(latest_.front().frame);
  latest_.erase(latest_.begin());
  return frame;
}

}  // namespace wsdf::daemon
