#include "daemon/runtime/can_input.h"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace wsdf::runtime {
namespace {

constexpr std::string_view kUnixPrefix = "unix:";
/// Frames read per readiness event before yielding to the other handlers of the io_context.
constexpr int kMaxFramesPerWakeup = 256;

/// Binds an AF_UNIX datagram socket at `path`; -1 with `*error` on failure.
int BindUnixDatagram(const std::string& path, std::string* error) {
  sockaddr_un address{};
  if (path.empty() || path.size() >= sizeof(address.sun_path)) {
    *error = "unix: socket path must have 1 to " + std::to_string(sizeof(address.sun_path) - 1) + " bytes";
    return -1;
  }
  struct stat info {};
  if (lstat(path.c_str(), &info) == 0) {
    if (!S_ISSOCK(info.st_mode)) {
      *error = path + ": exists and is not a socket";
      return -1;
    }
    unlink(path.c_str());
  }
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    *error = std::string("socket(AF_UNIX): ") + std::strerror(errno);
    return -1;
  }
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.data(), path.size());
  if (bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
    *error = path + ": bind: " + std::strerror(errno);
    close(fd);
    return -1;
  }
  return fd;
}

}  // namespace

std::unique_ptr<CanInput> CanInput::Open(boost::asio::io_context& io, const can::SocketCanOptions& socket,
                                         FrameCallback on_frame, ErrorCallback on_error, std::string* error) {
  std::unique_ptr<can::SocketCanReader> reader;
  std::string unix_path;
  if (socket.interface.starts_with(kUnixPrefix)) {
    unix_path = socket.interface.substr(kUnixPrefix.size());
    const int fd = BindUnixDatagram(unix_path, error);
    if (fd < 0) return nullptr;
    reader = std::make_unique<can::SocketCanReader>(fd);
  } else {
    reader = can::SocketCanReader::Open(socket, error);
    if (!reader) {
      *error = socket.interface + ": " + *error;
      return nullptr;
    }
  }
  return std::unique_ptr<CanInput>(new CanInput(io, std::move(reader), socket.interface, std::move(unix_path),
                                                std::move(on_frame), std::move(on_error)));
}

CanInput::CanInput(boost::asio::io_context& io, std::unique_ptr<can::SocketCanReader> reader,
                   std::string name, std::string unix_path, FrameCallback on_frame, ErrorCallback on_error)
    : reader_(std::move(reader)),
      descriptor_(io, reader_->fd()),
      name_(std::move(name)),
      unix_path_(std::move(unix_path)),
      on_frame_(std::move(on_frame)),
      on_error_(std::move(on_error)) {
  Wait();
}

CanInput::~CanInput() { Stop(); }

void CanInput::Stop() {
  if (!running_) return;
  running_ = false;
  boost::system::error_code ignored;
  descriptor_.cancel(ignored);
  descriptor_.release();  // The reader owns and closes the fd.
  if (!unix_path_.empty()) unlink(unix_path_.c_str());
}

void CanInput::Wait() {
  descriptor_.async_wait(boost::asio::posix::stream_descriptor::wait_read,
                         [this](const boost::system::error_code& ec) {
                           if (ec || !running_) return;
                           ReadAvailable();
                           if (running_) Wait();
                         });
}

void CanInput::ReadAvailable() {
  can::CanFrame frame;
  std::string error;
  for (int i = 0; i < kMaxFramesPerWakeup; ++i) {
    switch (reader_->Read(&frame, 0, &error)) {
      case can::CanReadStatus::kFrame:
        on_frame_(frame);
        break;
      case can::CanReadStatus::kTimeout:
        return;
      case can::CanReadStatus::kRejected:
        if (on_error_) on_error_(name_ + ": " + error);
        break;
      case can::CanReadStatus::kError:
        if (on_error_) on_error_(name_ + ": " + error);
        return;
      case can::CanReadStatus::kClosed:
        if (on_error_) on_error_(name_ + ": closed");
        return;
    }
  }
}

}  // namespace wsdf::runtime
