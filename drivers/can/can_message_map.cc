#include "drivers/can/can_message_map.h"

#include <cmath>
#include <set>
#include <utility>

#include "drivers/can/can_frame.h"

namespace wsdf::can {

MessageKind CanMessageSpec::Kind() const {
  for (const CanSignal& signal : signals) {
    if (IsWheelTarget(signal.target)) return MessageKind::kWheel;
  }
  return MessageKind::kImu;
}

std::string CanMessageSpec::Validate() const {
  const std::string where = "message '" + name + "': ";
  if (name.empty()) return "message without a name";
  if (id > (extended ? CanFrame::kExtendedIdMask : CanFrame::kStandardIdMask)) {
    return where +
           (extended ? "extended id above 0x1FFFFFFF" : "standard id above 0x7FF (set extended: true?)");
  }
  if (fd ? !IsValidFdLength(length) : length > CanFrame::kMaxClassicLength) {
    return where + "invalid payload length " + std::to_string(length) +
           (fd ? " for CAN FD" : " (classic max 8)");
  }
  if (!std::isfinite(timeout_s) || timeout_s <= 0.0) return where + "timeout must be positive";
  if (signals.empty()) return where + "has no signals";
  bool imu = false, wheel = false;
  std::set<std::string> names;
  std::set<SignalTarget> targets;
  for (const CanSignal& signal : signals) {
    if (std::string error = signal.Validate(length); !error.empty()) return where + error;
    if (!names.insert(signal.name).second) return where + "duplicate signal name '" + signal.name + "'";
    if (signal.target != SignalTarget::kNone && !targets.insert(signal.target).second) {
      return where + "two signals fill " + std::string(SignalTargetName(signal.target));
    }
    imu = imu || IsImuTarget(signal.target);
    wheel = wheel || IsWheelTarget(signal.target);
  }
  if (imu && wheel) return where + "mixes imu.* and wheel.* targets; split it into one kind per message";
  if (!imu && !wheel) return where + "no signal has a target";
  return {};
}

std::string CanMessageMap::Validate() const {
  std::set<std::pair<std::uint32_t, bool>> ids;
  std::set<std::string> names;
  for (const CanMessageSpec& message : messages) {
    if (std::string error = message.Validate(); !error.empty()) return error;
    if (!ids.insert({message.id, message.extended}).second) {
      return "message '" + message.name + "': id used by another message";
    }
    if (!names.insert(message.name).second) return "duplicate message name '" + message.name + "'";
  }
  return {};
}

const CanMessageSpec* CanMessageMap::Find(std::uint32_t id, bool extended) const {
  for (const CanMessageSpec& message : messages) {
    if (message.id == id && message.extended == extended) return &message;
  }
  return nullptr;
}

const CanMessageSpec* CanMessageMap::FindByName(const std::string& name) const {
  for (const CanMessageSpec& message : messages) {
    if (message.name == name) return &message;
  }
  return nullptr;
}

}  // namespace wsdf::can
