#include "drivers/can/can_receive_metadata.h"

#include <sys/time.h>

#include <cstring>
#include <ctime>

namespace wsdf::can {
namespace {

template <typename T>
bool ReadPayload(const cmsghdr& header, T* value) {
  if (header.cmsg_len < CMSG_LEN(sizeof(T))) return false;
  std::memcpy(value, CMSG_DATA(&header), sizeof(T));
  return true;
}

}  // namespace

CanReceiveMetadata ParseCanReceiveMetadata(const msghdr& message) {
  CanReceiveMetadata metadata;
  metadata.local_origin = (message.msg_flags & MSG_DONTROUTE) != 0;
  msghdr copy = message;  // CMSG_NXTHDR takes a non-const pointer.
  for (cmsghdr* header = CMSG_FIRSTHDR(&copy); header != nullptr; header = CMSG_NXTHDR(&copy, header)) {
    if (header->cmsg_level != SOL_SOCKET) continue;
    if (header->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      if (ReadPayload(*header, &ts)) {
        metadata.stamp = SensorTime(SensorDuration(std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec));
      }
    } else if (header->cmsg_type == SCM_TIMESTAMP && !metadata.stamp) {
      timeval tv{};
      if (ReadPayload(*header, &tv)) {
        metadata.stamp =
            SensorTime(SensorDuration(std::int64_t{tv.tv_sec} * 1'000'000'000 + tv.tv_usec * 1000));
      }
    } else if (header->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t drops = 0;
      if (ReadPayload(*header, &drops)) metadata.drop_count = drops;
    }
  }
  return metadata;
}

}  // namespace wsdf::can
