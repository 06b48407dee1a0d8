#include "drivers/can/socketcan_reader.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cassert>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <span>

#include "drivers/can/can_frame_bytes.h"
#include "drivers/can/can_receive_metadata.h"
#include "drivers/socket/kernel_receive_stamp.h"

namespace wsdf::can {
namespace {

std::string ErrnoMessage(const std::string& what) { return what + ": " + std::strerror(errno); }

SensorTime RealtimeNow() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return SensorTime(SensorDuration(std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec));
}

template <typename T>
bool SetOption(int fd, int level, int name, const T& value, const char* what, std::string* error) {
  if (setsockopt(fd, level, name, &value, sizeof value) == 0) return true;
  *error = ErrnoMessage(std::string("setsockopt ") + what);
  return false;
}

bool SetFilters(int fd, const std::vector<CanFilter>& filters, std::string* error) {
  if (filters.empty()) return true;  // Kernel default: one {0, 0} filter, everything passes.
  std::vector<can_filter> raw(filters.size());
  for (std::size_t i = 0; i < filters.size(); ++i) {
    raw[i].can_id = filters[i].can_id | (filters[i].inverted ? CAN_INV_FILTER : 0u);
    raw[i].can_mask = filters[i].mask;
  }
  if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, raw.data(),
                 static_cast<socklen_t>(raw.size() * sizeof(can_filter))) == 0) {
    return true;
  }
  *error = ErrnoMessage("setsockopt CAN_RAW_FILTER");
  return false;
}

bool Configure(int fd, const SocketCanOptions& options, std::string* error) {
  const int one = 1;
  const can_err_mask_t error_mask = options.receive_error_frames ? CAN_ERR_MASK : 0u;
  return SetFilters(fd, options.filters, error) &&
         SetOption(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, error_mask, "CAN_RAW_ERR_FILTER", error) &&
         (!options.receive_fd_frames ||
          SetOption(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, one, "CAN_RAW_FD_FRAMES", error)) &&
         SetOption(fd, SOL_SOCKET, SO_RXQ_OVFL, one, "SO_RXQ_OVFL", error) &&
         (options.receive_buffer_bytes == 0 ||
          SetOption(fd, SOL_SOCKET, SO_RCVBUF, options.receive_buffer_bytes, "SO_RCVBUF", error));
}

bool Bind(int fd, const std::string& interface, std::string* error) {
  sockaddr_can address{};
  address.can_family = AF_CAN;
  if (interface != "any") {
    const unsigned index = if_nametoindex(interface.c_str());
    if (index == 0) {
      *error = ErrnoMessage("interface '" + interface + "'");
      return false;
    }
    address.can_ifindex = static_cast<int>(index);
  }
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) return true;
  *error = ErrnoMessage("bind to '" + interface + "'");
  return false;
}

}  // namespace

std::string SocketCanOptions::Validate() const {
  if (interface.empty() || interface.size() >= IFNAMSIZ) return "interface name must be 1..15 characters";
  if (filters.size() > CAN_RAW_FILTER_MAX) return "at most 512 CAN filters";
  if (receive_buffer_bytes < 0) return "receive_buffer_bytes must be >= 0";
  return {};
}

std::unique_ptr<SocketCanReader> SocketCanReader::Open(const SocketCanOptions& options, std::string* error) {
  assert(options.Validate().empty());
  const int fd = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    *error = ErrnoMessage("socket(PF_CAN, SOCK_RAW, CAN_RAW)");
    return nullptr;
  }
  auto reader = std::make_unique<SocketCanReader>(fd);
  if (!Configure(fd, options, error) || !Bind(fd, options.interface, error)) return nullptr;
  return reader;
}

SocketCanReader::SocketCanReader(int fd) : fd_(fd) {
  // Best effort: a socket that refuses still works, frames are then stamped with clock_gettime.
  (void)EnableKernelReceiveStamps(fd_);
}

SocketCanReader::~SocketCanReader() {
  if (fd_ >= 0) close(fd_);
}

CanReadStatus SocketCanReader::Read(CanFrame* frame, int timeout_ms, std::string* error) {
  pollfd waiting{.fd = fd_, .events = POLLIN, .revents = 0};
  const int ready = poll(&waiting, 1, timeout_ms);
  if (ready < 0 && errno != EINTR) {
    ++stats_.read_errors;
    *error = ErrnoMessage("poll");
    return CanReadStatus::kError;
  }
  if (ready <= 0) return CanReadStatus::kTimeout;
  alignas(canfd_frame) std::uint8_t buffer[CANFD_MTU + 8];
  alignas(cmsghdr)
      std::uint8_t control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t)) + 64];
  iovec io{.iov_base = buffer, .iov_len = sizeof buffer};
  msghdr message{};
  message.msg_iov = &io;
  message.msg_iovlen = 1;
  message.msg_control = control;
  message.msg_controllen = sizeof control;
  const ssize_t size = recvmsg(fd_, &message, MSG_DONTWAIT);
  if (size < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return CanReadStatus::kTimeout;
    ++stats_.read_errors;
    *error = ErrnoMessage("recvmsg");
    return errno == ENETDOWN || errno == ENODEV ? CanReadStatus::kClosed : CanReadStatus::kError;
  }
  if (size == 0 && (waiting.revents & POLLHUP) != 0) return CanReadStatus::kClosed;
  if ((message.msg_flags & MSG_TRUNC) != 0) {
    ++stats_.rejected;
    *error = "datagram larger than a CAN FD frame";
    return CanReadStatus::kRejected;
  }
  return Accept(buffer, static_cast<std::size_t>(size), message, frame, error);
}

CanReadStatus SocketCanReader::Accept(const std::uint8_t* bytes, std::size_t size, const msghdr& message,
                                      CanFrame* frame, std::string* error) {
  std::optional<CanFrame> decoded = CanFrameFromBytes(std::span<const std::uint8_t>(bytes, size), error);
  if (!decoded) {
    ++stats_.rejected;
    return CanReadStatus::kRejected;
  }
  const CanReceiveMetadata metadata = ParseCanReceiveMetadata(message);
  if (metadata.drop_count) stats_.kernel_drops = *metadata.drop_count;
  if (metadata.stamp) {
    decoded->stamp = *metadata.stamp;
  } else {
    ++stats_.without_kernel_stamp;
    decoded->stamp = RealtimeNow();
  }
  ++stats_.frames;
  if (decoded->fd) ++stats_.fd_frames;
  if (decoded->error) {
    ++stats_.error_frames;
    bus_status_.Update(*decoded);
  }
  *frame = *decoded;
  return CanReadStatus::kFrame;
}

bool SocketCanReader::Write(const CanFrame& frame, std::string* error) {
  const std::vector<std::uint8_t> bytes = CanFrameToBytes(frame);
  const ssize_t written = send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  if (written == static_cast<ssize_t>(bytes.size())) return true;
  *error = written < 0 ? ErrnoMessage("send") : "short write of a CAN frame";
  return false;
}

}  // namespace wsdf::can
