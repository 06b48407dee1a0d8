#include "daemon/server/pose_server.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include <spdlog/spdlog.h>
#include "daemon/server/asio_includes.h"

#include "daemon/server/pose_json.h"

namespace wsdf::daemon {

namespace asio = boost::asio;
using boost::system::error_code;

namespace {

/// The first bytes of a client's line, safe for a log: control and non-ASCII bytes become '?'.
std::string Printable(std::string_view line) {
  constexpr std::size_t kShownBytes = 80;
  std::string shown(line.substr(0, kShownBytes));
  for (char& c : shown) {
    if (c < 0x20 || c > 0x7e) c = '?';
  }
  if (line.size() > kShownBytes) shown += "...";
  return shown;
}

}  // namespace

std::shared_ptr<PoseServer> PoseServer::Create(asio::io_context& io, PoseServerOptions options,
                                               DaemonService* service) {
  return std::shared_ptr<PoseServer>(new PoseServer(io, std::move(options), service));
}

PoseServer::PoseServer(asio::io_context& io, PoseServerOptions options, DaemonService* service)
    : options_(std::move(options)),
      service_(service),
      strand_(asio::make_strand(io)),
      counters_(std::make_shared<PoseServerCounters>()),
      handler_(service_, options_, counters_, strand_),
      unix_acceptor_(strand_),
      tcp_acceptor_(strand_),
      accept_retry_timer_(strand_) {}

PoseServer::~PoseServer() { RemoveSocketFile(); }

std::string PoseServer::Start() {
  if (const std::string error = options_.Validate(); !error.empty()) return "pose server: " + error;
  if (!options_.unix_socket_path.empty()) {
    if (std::string error = OpenUnixSocket(); !error.empty()) return error;
  }
  if (options_.tcp_enabled) {
    if (std::string error = OpenTcpSocket(); !error.empty()) {
      error_code ignored;
      unix_acceptor_.close(ignored);
      RemoveSocketFile();
      return error;
    }
  }
  asio::post(strand_, [self = shared_from_this()] {
    if (self->unix_acceptor_.is_open()) self->AcceptNext(self->unix_acceptor_, false);
    if (self->tcp_acceptor_.is_open()) self->AcceptNext(self->tcp_acceptor_, true);
  });
  return {};
}

std::string PoseServer::OpenUnixSocket() {
  const std::string& path = options_.unix_socket_path;
  const std::string prefix = "pose server: unix socket " + path + ": ";
  struct stat info {};
  if (::lstat(path.c_str(), &info) == 0) {
    if (!S_ISSOCK(info.st_mode)) return prefix + "exists and is not a socket; not removing it";
    asio::local::stream_protocol::socket probe(strand_);
    error_code error;
    probe.connect(asio::local::stream_protocol::endpoint(path), error);
    if (!error) return prefix + "another process is listening on it";
    if (error != asio::error::connection_refused) return prefix + "cannot probe it: " + error.message();
    if (::unlink(path.c_str()) != 0)
      return prefix + "cannot remove the stale socket: " + std::strerror(errno);
    spdlog::info("pose server: removed the stale socket {}", path);
  }
  error_code error;
  unix_acceptor_.open(asio::local::stream_protocol(), error);
  if (!error) unix_acceptor_.bind(asio::local::stream_protocol::endpoint(path), error);
  if (error) return prefix + error.message();
  socket_file_created_ = true;
  if (::chmod(path.c_str(), static_cast<mode_t>(options_.unix_socket_mode)) != 0) {
    return prefix + "chmod: " + std::strerror(errno);
  }
  unix_acceptor_.listen(asio::socket_base::max_listen_connections, error);
  if (error) return prefix + "listen: " + error.message();
  return {};
}

std::string PoseServer::OpenTcpSocket() {
  const std::string prefix =
      "pose server: tcp " + options_.tcp_bind_address + ":" + std::to_string(options_.tcp_port) + ": ";
  error_code error;
  const asio::ip::address address = asio::ip::make_address(options_.tcp_bind_address, error);
  if (error) return prefix + error.message();
  const asio::ip::tcp::endpoint endpoint(address, static_cast<unsigned short>(options_.tcp_port));
  tcp_acceptor_.open(endpoint.protocol(), error);
  if (!error) tcp_acceptor_.set_option(asio::socket_base::reuse_address(true), error);
  if (!error) tcp_acceptor_.bind(endpoint, error);
  if (!error) tcp_acceptor_.listen(asio::socket_base::max_listen_connections, error);
  if (error) return prefix + error.message();
  bound_tcp_port_ = tcp_acceptor_.local_endpoint().port();
  return {};
}

template <typename Acceptor>
void PoseServer::AcceptNext(Acceptor& acceptor, bool is_tcp) {
  auto socket = std::make_shared<PoseSession::Socket>(strand_);
  acceptor.async_accept(
      *socket, [self = shared_from_this(), &acceptor, socket, is_tcp](const error_code& error) {
        if (self->stopped_ || error == asio::error::operation_aborted) return;
        if (error) {
          // E.g. EMFILE: count, and try again a little later rather than spinning.
          self->counters_->accept_errors.fetch_add(1, std::memory_order_relaxed);
          spdlog::warn("pose server: accept failed: {}", error.message());
          self->accept_retry_timer_.expires_after(std::chrono::milliseconds(100));
          self->accept_retry_timer_.async_wait([self, &acceptor, is_tcp](const error_code& timer_error) {
            if (!timer_error && !self->stopped_) self->AcceptNext(acceptor, is_tcp);
          });
          return;
        }
        self->OnAccepted(socket, is_tcp);
        self->AcceptNext(acceptor, is_tcp);
      });
}

void PoseServer::OnAccepted(std::shared_ptr<PoseSession::Socket> socket, bool is_tcp) {
  if (open_sessions_ >= static_cast<std::size_t>(options_.max_clients)) return Reject(std::move(socket));
  if (is_tcp) {
    error_code ignored;
    socket->set_option(asio::ip::tcp::no_delay(true), ignored);
  }
  const PoseSession::Limits limits{static_cast<std::size_t>(options_.max_request_line_bytes),
                                   static_cast<std::size_t>(options_.max_client_buffer_bytes)};
  // The aliasing constructor: the listener base is private, so the conversion is made here.
  const std::shared_ptr<PoseSessionListener> listener(shared_from_this(),
                                                      static_cast<PoseSessionListener*>(this));
  auto session = std::make_shared<PoseSession>(std::move(*socket), limits, listener, counters_);
  ++open_sessions_;
  sessions_.emplace(session.get(), session);
  counters_->clients_accepted.fetch_add(1, std::memory_order_relaxed);
  counters_->clients_connected.store(open_sessions_, std::memory_order_relaxed);
  session->Start();
  session->Send(ToProtocolLine(PoseRequestHandler::VersionObject()));
}

void PoseServer::Reject(std::shared_ptr<PoseSession::Socket> socket) {
  counters_->clients_rejected.fetch_add(1, std::memory_order_relaxed);
  if (std::uint64_t suppressed = 0; rejected_log_.Allow(&suppressed)) {
    spdlog::warn("pose server: refused a connection, {} clients already ({} more refusals not logged)",
                 options_.max_clients, suppressed);
  }
  auto line = std::make_shared<const std::string>(ToProtocolLine(PoseRequestHandler::ErrorObject(
      "too_many_clients", "the server has " + std::to_string(options_.max_clients) + " clients already")));
  asio::async_write(*socket, asio::buffer(*line), [socket, line](const error_code&, std::size_t) {
    error_code ignored;
    socket->shutdown(PoseSession::Socket::shutdown_both, ignored);
    socket->close(ignored);
  });
}

void PoseServer::Stop() {
  if (stopped_.exchange(true)) return;
  RemoveSocketFile();
  asio::post(strand_, [self = shared_from_this()] { self->CloseAll(); });
}

void PoseServer::CloseAll() {
  error_code ignored;
  unix_acceptor_.close(ignored);
  tcp_acceptor_.close(ignored);
  accept_retry_timer_.cancel();
  auto sessions = std::move(sessions_);
  sessions_.clear();
  for (auto& [raw, session] : sessions) session->Close();
}

void PoseServer::RemoveSocketFile() {
  if (!socket_file_created_) return;
  socket_file_created_ = false;
  ::unlink(options_.unix_socket_path.c_str());
}

void PoseServer::PublishPose(const PoseMessage& pose) {
  counters_->poses_published.fetch_add(1, std::memory_order_relaxed);
  asio::post(strand_, [self = shared_from_this(), pose] { self->FanOut(pose); });
}

void PoseServer::FanOut(const PoseMessage& pose) {
  PoseSession::Line line;
  for (auto& [raw, session] : sessions_) {
    if (!session->subscribed()) continue;
    if (line == nullptr) line = std::make_shared<const std::string>(ToProtocolLine(PoseToJson(pose)));
    session->OfferPose(line);
  }
}

void PoseServer::OnRequestLine(const std::shared_ptr<PoseSession>& session, std::string_view line) {
  const auto bad_requests = [this] {
    return counters_->requests_malformed.load(std::memory_order_relaxed) +
           counters_->requests_unknown.load(std::memory_order_relaxed);
  };
  const std::uint64_t bad_before = bad_requests();
  handler_.Handle(session, line);
  if (bad_requests() == bad_before) return;
  if (std::uint64_t suppressed = 0; bad_request_log_.Allow(&suppressed)) {
    spdlog::info("pose server: bad request '{}' ({} more not logged)", Printable(line), suppressed);
  }
}

void PoseServer::OnLineTooLong(const std::shared_ptr<PoseSession>& session) {
  counters_->request_lines_too_long.fetch_add(1, std::memory_order_relaxed);
  session->Send(ToProtocolLine(PoseRequestHandler::ErrorObject(
      "line_too_long",
      "request line longer than " + std::to_string(options_.max_request_line_bytes) + " bytes; discarded")));
}

void PoseServer::OnSessionClosed(PoseSession* session) {
  if (std::uint64_t suppressed = 0; session->dropped_slow() && dropped_log_.Allow(&suppressed)) {
    spdlog::warn(
        "pose server: dropped a client that did not read ({} bytes queued; {} more drops not logged)",
        options_.max_client_buffer_bytes, suppressed);
  }
  --open_sessions_;
  counters_->clients_connected.store(open_sessions_, std::memory_order_relaxed);
  // Erased later: this may run inside FanOut's loop over sessions_.
  asio::post(strand_, [self = shared_from_this(), session] { self->sessions_.erase(session); });
}

}  // namespace wsdf::daemon
