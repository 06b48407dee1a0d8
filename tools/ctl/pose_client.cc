#include "tools/ctl/pose_client.h"

#include <vector>

#include "daemon/server/asio_includes.h"

namespace wsdf::ctl {

namespace asio = boost::asio;
using boost::system::error_code;

bool PoseClient::RunUntil(const bool& done, Timeout timeout) {
  io_.restart();
  if (timeout) {
    const auto deadline = std::chrono::steady_clock::now() + *timeout;
    while (!done && io_.run_one_until(deadline) > 0) {
    }
  } else {
    while (!done && io_.run_one() > 0) {
    }
  }
  if (done) return true;
  error_code ignored;
  socket_.cancel(ignored);
  io_.restart();
  while (!done && io_.run_one() > 0) {
  }
  return false;
}

std::string PoseClient::ConnectUnix(const std::string& path, std::chrono::milliseconds timeout) {
  bool done = false;
  error_code result;
  const asio::generic::stream_protocol::endpoint endpoint{asio::local::stream_protocol::endpoint(path)};
  socket_.async_connect(endpoint, [&](const error_code& error) {
    result = error;
    done = true;
  });
  if (!RunUntil(done, timeout)) return "connecting to " + path + " timed out";
  if (result) return "cannot connect to " + path + ": " + result.message();
  return {};
}

std::string PoseClient::ConnectTcp(const std::string& host, const std::string& port,
                                   std::chrono::milliseconds timeout) {
  asio::ip::tcp::resolver resolver(io_);
  error_code error;
  const auto results = resolver.resolve(host, port, asio::ip::tcp::resolver::numeric_service, error);
  if (error) return "cannot resolve " + host + ":" + port + ": " + error.message();
  std::string last_error = "no address for " + host;
  for (const auto& entry : results) {
    bool done = false;
    error_code result;
    error_code ignored;
    socket_.close(ignored);
    socket_.async_connect(asio::generic::stream_protocol::endpoint(entry.endpoint()),
                          [&](const error_code& e) {
                            result = e;
                            done = true;
                          });
    if (!RunUntil(done, timeout)) {
      last_error = "connecting to " + host + ":" + port + " timed out";
      continue;
    }
    if (!result) {
      socket_.set_option(asio::ip::tcp::no_delay(true), ignored);
      return {};
    }
    last_error = "cannot connect to " + host + ":" + port + ": " + result.message();
  }
  return last_error;
}

bool PoseClient::WriteLine(const std::string& line, std::chrono::milliseconds timeout) {
  const std::string bytes = line + "\n";
  bool done = false;
  error_code result;
  asio::async_write(socket_, asio::buffer(bytes), [&](const error_code& error, std::size_t) {
    result = error;
    done = true;
  });
  return RunUntil(done, timeout) && !result;
}

PoseClient::ReadResult PoseClient::ReadLine(std::string* line, Timeout timeout) {
  bool done = false;
  error_code result;
  std::size_t length = 0;
  asio::async_read_until(socket_, asio::dynamic_buffer(buffer_), '\n',
                         [&](const error_code& error, std::size_t n) {
                           result = error;
                           length = n;
                           done = true;
                         });
  if (!RunUntil(done, timeout)) return ReadResult::kTimeout;
  if (result) return ReadResult::kClosed;
  line->assign(buffer_, 0, length - 1);
  buffer_.erase(0, length);
  return ReadResult::kLine;
}

}  // namespace wsdf::ctl
