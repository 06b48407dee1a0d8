#include "drivers/can/can_frame_bytes.h"

#include <linux/can.h>

#include <algorithm>
#include <cassert>
#include <cstring>

namespace wsdf::can {
namespace {

canid_t ToCanId(const CanFrame& frame) {
  canid_t id = frame.id & (frame.extended || frame.error ? CAN_EFF_MASK : CAN_SFF_MASK);
  if (frame.extended) id |= CAN_EFF_FLAG;
  if (frame.remote) id |= CAN_RTR_FLAG;
  if (frame.error) id |= CAN_ERR_FLAG;
  return id;
}

void FromCanId(canid_t id, CanFrame* frame) {
  frame->error = (id & CAN_ERR_FLAG) != 0;
  frame->extended = (id & CAN_EFF_FLAG) != 0;
  frame->remote = (id & CAN_RTR_FLAG) != 0;
  frame->id = id & (frame->extended || frame->error ? CAN_EFF_MASK : CAN_SFF_MASK);
}

}  // namespace

std::optional<CanFrame> CanFrameFromBytes(std::span<const std::uint8_t> bytes, std::string* error) {
  CanFrame frame;
  if (bytes.size() == CAN_MTU) {
    struct can_frame raw;
    std::memcpy(&raw, bytes.data(), sizeof raw);
    if (raw.len > CAN_MAX_DLEN) {
      *error = "classic CAN frame with length " + std::to_string(raw.len) + " > 8";
      return std::nullopt;
    }
    FromCanId(raw.can_id, &frame);
    frame.length = raw.len;
    if (raw.len == CAN_MAX_DLEN && raw.len8_dlc > CAN_MAX_DLEN && raw.len8_dlc <= CAN_MAX_RAW_DLC) {
      frame.len8_dlc = raw.len8_dlc;
    }
    if (!frame.remote) std::copy_n(raw.data, raw.len, frame.data.begin());
    return frame;
  }
  if (bytes.size() == CANFD_MTU) {
    struct canfd_frame raw;
    std::memcpy(&raw, bytes.data(), sizeof raw);
    if (!IsValidFdLength(raw.len)) {
      *error = "CAN FD frame with invalid length " + std::to_string(raw.len);
      return std::nullopt;
    }
    FromCanId(raw.can_id, &frame);
    frame.remote = false;  // FD has no remote frames.
    frame.fd = true;
    frame.fd_flags = static_cast<std::uint8_t>(raw.flags & (CANFD_BRS | CANFD_ESI));
    frame.length = raw.len;
    std::copy_n(raw.data, raw.len, frame.data.begin());
    return frame;
  }
  *error = "CAN frame image of " + std::to_string(bytes.size()) + " bytes (expected 16 or 72)";
  return std::nullopt;
}

std::vector<std::uint8_t> CanFrameToBytes(const CanFrame& frame) {
  if (frame.fd) {
    assert(IsValidFdLength(frame.length));
    struct canfd_frame raw {};
    raw.can_id = ToCanId(frame) & ~CAN_RTR_FLAG;
    raw.len = frame.length;
    raw.flags = static_cast<__u8>(frame.fd_flags | CANFD_FDF);
    std::copy_n(frame.data.begin(), frame.length, raw.data);
    std::vector<std::uint8_t> bytes(sizeof raw);
    std::memcpy(bytes.data(), &raw, sizeof raw);
    return bytes;
  }
  assert(frame.length <= CAN_MAX_DLEN);
  struct can_frame raw {};
  raw.can_id = ToCanId(frame);
  raw.len = frame.length;
  raw.len8_dlc = frame.len8_dlc;
  if (!frame.remote) std::copy_n(frame.data.begin(), frame.length, raw.data);
  std::vector<std::uint8_t> bytes(sizeof raw);
  std::memcpy(bytes.data(), &raw, sizeof raw);
  return bytes;
}

}  // namespace wsdf::can
