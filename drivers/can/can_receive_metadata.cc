#include "drivers/can/can_receive_metadata.h"

#include <cstdint>

#include "drivers/socket/kernel_receive_stamp.h"

namespace wsdf::can {

CanReceiveMetadata ParseCanReceiveMetadata(const msghdr& message) {
  CanReceiveMetadata metadata;
  metadata.local_origin = (message.msg_flags & MSG_DONTROUTE) != 0;
  msghdr copy = message;  // CMSG_NXTHDR takes a non-const pointer.
  for (cmsghdr* header = CMSG_FIRSTHDR(&copy); header != nullptr; header = CMSG_NXTHDR(&copy, header)) {
    if (header->cmsg_level != SOL_SOCKET || header->cmsg_type != SO_RXQ_OVFL) continue;
    std::uint32_t drops = 0;
    if (ReadControlPayload(*header, &drops)) metadata.drop_count = drops;
  }
  metadata.stamp = ReadKernelReceiveStamp(message);
  return metadata;
}

}  // namespace wsdf::can
