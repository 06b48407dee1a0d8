#include "daemon/server/pose_session.h"

#include <cstring>
#include <utility>

#include "daemon/server/asio_includes.h"

namespace wsdf::daemon {

namespace asio = boost::asio;

PoseSession::PoseSession(Socket socket, Limits limits, std::weak_ptr<PoseSessionListener> listener,
                         std::shared_ptr<PoseServerCounters> counters)
    : socket_(std::move(socket)),
      limits_(limits),
      listener_(std::move(listener)),
      counters_(std::move(counters)),
      rate_timer_(socket_.get_executor()) {}

void PoseSession::Start() {
  boost::system::error_code error;
  socket_.non_blocking(true, error);  // Flush() writes what the kernel takes without waiting.
  if (error) return Close();
  ReadSome();
}

void PoseSession::ReadSome() {
  socket_.async_read_some(asio::buffer(read_buffer_),
                          [self = shared_from_this()](const boost::system::error_code& error, std::size_t n) {
                            if (self->closed_) return;
                            if (error) return self->Close();
                            self->ConsumeBytes(n);
                            if (!self->closed_) self->ReadSome();
                          });
}

void PoseSession::ConsumeBytes(std::size_t count) {
  std::size_t begin = 0;
  while (begin < count && !closed_) {
    const void* newline = std::memchr(read_buffer_.data() + begin, '\n', count - begin);
    const std::size_t end =
        newline != nullptr ? static_cast<std::size_t>(static_cast<const char*>(newline) - read_buffer_.data())
                           : count;
    if (!discarding_line_) {
      if (partial_line_.size() + (end - begin) > limits_.max_request_line_bytes) {
        discarding_line_ = true;
        partial_line_.clear();
        if (auto listener = listener_.lock()) listener->OnLineTooLong(shared_from_this());
      } else {
        partial_line_.append(read_buffer_.data() + begin, end - begin);
      }
    }
    if (newline == nullptr) break;
    if (!discarding_line_) {
      if (!partial_line_.empty() && partial_line_.back() == '\r') partial_line_.pop_back();
      if (auto listener = listener_.lock()) listener->OnRequestLine(shared_from_this(), partial_line_);
    }
    discarding_line_ = false;
    partial_line_.clear();
    begin = end + 1;
  }
}

void PoseSession::Send(Line line) {
  if (closed_ || line == nullptr || line->empty()) return;
  if (buffered_bytes_ + line->size() > limits_.max_buffer_bytes) {
    counters_->clients_dropped_slow.fetch_add(1, std::memory_order_relaxed);
    dropped_slow_ = true;
    Close();
    return;
  }
  buffered_bytes_ += line->size();
  queued_.push_back(std::move(line));
  if (!waiting_writable_) Flush();
}

void PoseSession::Flush() {
  constexpr std::size_t kMaxBuffersPerWrite = 64;
  while (!queued_.empty() && !closed_) {
    write_buffers_.clear();
    for (std::size_t i = 0; i < queued_.size() && i < kMaxBuffersPerWrite; ++i) {
      write_buffers_.push_back(asio::buffer(*queued_[i]) + (i == 0 ? front_offset_ : 0));
    }
    boost::system::error_code error;
    const std::size_t written = socket_.write_some(write_buffers_, error);
    if (error == asio::error::would_block || error == asio::error::try_again) break;
    if (error) return Close();
    ConsumeWritten(written);
  }
  if (queued_.empty() || closed_) return;
  waiting_writable_ = true;
  socket_.async_wait(Socket::wait_write, [self = shared_from_this()](const boost::system::error_code& error) {
    self->waiting_writable_ = false;
    if (self->closed_) return;
    if (error) return self->Close();
    self->Flush();
  });
}

void PoseSession::ConsumeWritten(std::size_t bytes) {
  counters_->bytes_sent.fetch_add(bytes, std::memory_order_relaxed);
  buffered_bytes_ -= bytes;
  while (bytes > 0) {
    const std::size_t left_in_front = queued_.front()->size() - front_offset_;
    if (bytes < left_in_front) {
      front_offset_ += bytes;
      return;
    }
    bytes -= left_in_front;
    front_offset_ = 0;
    queued_.pop_front();
  }
}

void PoseSession::Subscribe(double rate_hz) {
  subscribed_ = true;
  min_interval_ = rate_hz > 0.0 ? std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(1.0 / rate_hz))
                                : std::chrono::steady_clock::duration::zero();
  last_pose_sent_ = {};
  pending_pose_.reset();
}

void PoseSession::Unsubscribe() {
  subscribed_ = false;
  pending_pose_.reset();
  rate_timer_.cancel();
}

void PoseSession::OfferPose(const Line& pose_line) {
  if (!subscribed_ || closed_) return;
  const auto now = std::chrono::steady_clock::now();
  if (min_interval_ == std::chrono::steady_clock::duration::zero() ||
      now - last_pose_sent_ >= min_interval_) {
    last_pose_sent_ = now;
    return SendSubscribed(pose_line);
  }
  if (pending_pose_ != nullptr) counters_->poses_superseded.fetch_add(1, std::memory_order_relaxed);
  pending_pose_ = pose_line;
  ArmRateTimer();
}

void PoseSession::SendSubscribed(Line line) {
  counters_->poses_sent.fetch_add(1, std::memory_order_relaxed);
  Send(std::move(line));
}

void PoseSession::ArmRateTimer() {
  if (rate_timer_armed_) return;
  rate_timer_armed_ = true;
  rate_timer_.expires_at(last_pose_sent_ + min_interval_);
  rate_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& error) {
    self->rate_timer_armed_ = false;
    if (error || self->closed_ || !self->subscribed_ || self->pending_pose_ == nullptr) return;
    self->last_pose_sent_ = std::chrono::steady_clock::now();
    self->SendSubscribed(std::exchange(self->pending_pose_, nullptr));
  });
}

void PoseSession::Close() {
  if (closed_) return;
  closed_ = true;
  boost::system::error_code ignored;
  socket_.shutdown(Socket::shutdown_both, ignored);
  socket_.close(ignored);
  rate_timer_.cancel();
  queued_.clear();
  pending_pose_.reset();
  if (auto listener = listener_.lock()) listener->OnSessionClosed(this);
}

}  // namespace wsdf::daemon
