#include "drivers/socket/kernel_receive_stamp.h"

#include <sys/time.h>

#include <cstdint>
#include <ctime>

namespace wsdf {

std::optional<SensorTime> ReadKernelReceiveStamp(const msghdr& message) {
  std::optional<SensorTime> stamp;
  msghdr copy = message;  // CMSG_NXTHDR takes a non-const pointer.
  for (cmsghdr* header = CMSG_FIRSTHDR(&copy); header != nullptr; header = CMSG_NXTHDR(&copy, header)) {
    if (header->cmsg_level != SOL_SOCKET) continue;
    if (header->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      if (ReadControlPayload(*header, &ts))
        return SensorTime(SensorDuration(std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec));
    } else if (header->cmsg_type == SCM_TIMESTAMP && !stamp) {
      timeval tv{};
      if (ReadControlPayload(*header, &tv))
        stamp = SensorTime(SensorDuration(std::int64_t{tv.tv_sec} * 1'000'000'000 + tv.tv_usec * 1000));
    }
  }
  return stamp;
}

bool EnableKernelReceiveStamps(int fd) {
  const int one = 1;
  return setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) == 0;
}

}  // namespace wsdf
