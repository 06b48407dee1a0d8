#include "tools/replay/can_frame_sender.h"

#include <sys/socket.h>
#include <sys/time.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>
#include <vector>

#include "drivers/can/can_frame_bytes.h"

namespace wsdf::replay {
namespace {

constexpr std::string_view kUnixPrefix = "unix:";

sockaddr_un UnixAddress(const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.data(), path.size());
  return address;
}

}  // namespace

CanFrameSender::CanFrameSender(int unix_fd, std::string unix_path)
    : unix_fd_(unix_fd), unix_path_(std::move(unix_path)) {}

CanFrameSender::CanFrameSender(std::unique_ptr<can::SocketCanReader> socketcan)
    : socketcan_(std::move(socketcan)) {}

CanFrameSender::~CanFrameSender() {
  if (unix_fd_ >= 0) ::close(unix_fd_);
}

std::unique_ptr<CanFrameSender> CanFrameSender::Open(const std::string& target, std::string* error) {
  if (target.starts_with(kUnixPrefix)) {
    std::string path = target.substr(kUnixPrefix.size());
    if (path.empty() || path.size() >= sizeof(sockaddr_un::sun_path)) {
      *error = "CAN target '" + target + "': the socket path must have 1.." +
               std::to_string(sizeof(sockaddr_un::sun_path) - 1) + " characters";
      return nullptr;
    }
    const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) {
      *error = std::string("socket(AF_UNIX, SOCK_DGRAM): ") + std::strerror(errno);
      return nullptr;
    }
    // A local datagram socket queues only net.unix.max_dgram_qlen (10) datagrams at the receiver; a full
    // queue blocks the send (up to kSendTimeout, then the frame is counted as lost) instead of dropping,
    // as a CAN_RAW socket's larger buffer would hold them. A receiver that stays behind makes the replay
    // late, which ReplayStats counts.
    const timeval timeout{.tv_sec = 0, .tv_usec = 200000};
    if (::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout) != 0) {
      *error = std::string("setsockopt(SO_SNDTIMEO): ") + std::strerror(errno);
      ::close(fd);
      return nullptr;
    }
    return std::unique_ptr<CanFrameSender>(new CanFrameSender(fd, std::move(path)));
  }
  can::SocketCanOptions options;
  options.interface = target;
  options.filters = {};
  options.receive_error_frames = false;
  if (std::string e = options.Validate(); !e.empty()) {
    *error = "CAN target '" + target + "': " + e;
    return nullptr;
  }
  std::unique_ptr<can::SocketCanReader> socketcan = can::SocketCanReader::Open(options, error);
  if (!socketcan) {
    *error = "CAN target '" + target + "': " + *error;
    return nullptr;
  }
  return std::unique_ptr<CanFrameSender>(new CanFrameSender(std::move(socketcan)));
}

bool CanFrameSender::Send(const can::CanFrame& frame, std::string* error) {
  bool ok = false;
  if (socketcan_) {
    ok = socketcan_->Write(frame, error);
  } else {
    const std::vector<std::uint8_t> bytes = can::CanFrameToBytes(frame);
    const sockaddr_un address = UnixAddress(unix_path_);
    const ssize_t n = ::sendto(unix_fd_, bytes.data(), bytes.size(), 0,
                               reinterpret_cast<const sockaddr*>(&address), sizeof address);
    ok = n == static_cast<ssize_t>(bytes.size());
    if (!ok) *error = "CAN send to unix:" + unix_path_ + ": " + std::strerror(errno);
  }
  ++(ok ? stats_.sent : stats_.send_errors);
  return ok;
}

}  // namespace wsdf::replay
