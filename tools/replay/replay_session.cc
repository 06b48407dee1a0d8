#include "tools/replay/replay_session.h"

#include <algorithm>

namespace wsdf::replay {
namespace {

constexpr std::uint64_t kSampleEvery = 10;  // Datagrams per time-map sample (RS-16: every 13 ms of log).

}  // namespace

std::string ReplayOptions::Validate() const {
  if (pcap.empty() && candump.empty()) return "nothing to replay: give --pcap and/or --candump";
  if (!candump.empty() && can_target.empty()) return "a candump log needs a CAN target (--can-target)";
  if (!(speed >= 0.0 && speed <= 1e6)) return "speed must be 'max' or a number in (0, 1e6]";
  if (late_threshold.count() < 0) return "late threshold must be >= 0";
  if (!pcap.empty()) return udp.Validate();
  return {};
}

ReplaySession::ReplaySession(const ReplayOptions& options, const std::atomic<bool>* stop)
    : options_(options), stop_(stop), clock_(options.speed, stop) {}

std::unique_ptr<ReplaySession> ReplaySession::Open(const ReplayOptions& options,
                                                   const std::atomic<bool>* stop, std::string* error) {
  if (std::string e = options.Validate(); !e.empty()) {
    *error = e;
    return nullptr;
  }
  std::unique_ptr<ReplaySession> session(new ReplaySession(options, stop));
  if (!options.pcap.empty()) {
    PcapSourceOptions source;
    source.ports = {};  // Every UDP datagram of the capture.
    source.rate = 0.0;  // The session's clock paces the merged streams.
    session->pcap_ = PcapPacketSource::Open(options.pcap, source, error);
    if (!session->pcap_) return nullptr;
    session->udp_ = UdpDatagramSender::Open(options.udp, error);
    if (!session->udp_) return nullptr;
  }
  if (!options.candump.empty()) {
    session->candump_ = can::CandumpLogReader::Open(options.candump, error);
    if (!session->candump_) return nullptr;
    session->can_ = CanFrameSender::Open(options.can_target, error);
    if (!session->can_) return nullptr;
    session->next_can_ = session->candump_->Next();
  }
  return session;
}

const std::string& ReplaySession::first_input_error() const {
  static const std::string kNone;
  return candump_ ? candump_->first_error() : kNone;
}

void ReplaySession::StartClock(SensorTime first) {
  if (clock_.started()) return;
  clock_.Start(first);
  first_stamp_ = first;
}

void ReplaySession::Due(SensorTime stamp) {
  const std::chrono::nanoseconds late = clock_.Wait(stamp);
  if (late > options_.late_threshold) ++stats_.late_events;
  stats_.max_lateness = std::max(stats_.max_lateness, late);
  last_stamp_ = last_stamp_ ? std::max(*last_stamp_, stamp) : stamp;
}

void ReplaySession::KeepSendError(bool ok, const std::string& error) {
  if (!ok && first_send_error_.empty()) first_send_error_ = error;
}

void ReplaySession::SendCanUpTo(std::optional<SensorTime> limit) {
  while (next_can_ && (!limit || next_can_->frame.stamp <= *limit) && !stop_->load()) {
    StartClock(next_can_->frame.stamp);
    Due(next_can_->frame.stamp);
    if (stop_->load()) return;
    ++stats_.can_frames;
    std::string error;
    KeepSendError(can_->Send(next_can_->frame, &error), error);
    next_can_ = candump_->Next();
  }
}

std::string ReplaySession::Run() {
  const auto wall_start = std::chrono::steady_clock::now();
  std::string read_error;
  if (pcap_) {
    read_error = pcap_->Run([&](SensorTime stamp, std::uint16_t port, std::span<const std::uint8_t> payload) {
      if (stop_->load()) {
        pcap_->Stop();
        return;
      }
      StartClock(next_can_ ? std::min(stamp, next_can_->frame.stamp) : stamp);
      SendCanUpTo(stamp);
      Due(stamp);
      if (stop_->load()) {
        pcap_->Stop();
        return;
      }
      std::string error;
      KeepSendError(udp_->Send(port, payload, &error), error);
      if (stats_.udp_datagrams++ % kSampleEvery == 0) clock_.AddSample(stamp);
    });
  }
  SendCanUpTo(std::nullopt);
  Finish(wall_start);
  return read_error;
}

void ReplaySession::Finish(std::chrono::steady_clock::time_point wall_start) {
  stats_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (first_stamp_ && last_stamp_) stats_.log_seconds = ToSeconds(*last_stamp_ - *first_stamp_);
  if (pcap_) {
    stats_.pcap_malformed = pcap_->stats().malformed;
    stats_.udp_sent = udp_->stats().sent;
    stats_.udp_send_errors = udp_->stats().send_errors;
  }
  if (candump_) {
    stats_.can_sent = can_->stats().sent;
    stats_.can_send_errors = can_->stats().send_errors;
    stats_.candump_errors = candump_->stats().errors;
  }
  stats_.stopped = stop_->load();
}

}  // namespace wsdf::replay
