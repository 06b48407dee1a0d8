#include "drivers/can/can_message_decoder.h"

#include <cassert>
#include <span>
#include <utility>

#include "drivers/can/can_measurement_fields.h"
#include "drivers/can/can_signal_codec.h"

namespace wsdf::can {
namespace {

double SiValue(const CanSignal& signal, std::span<const std::uint8_t> payload) {
  return RawToPhysical(signal, ExtractRaw(payload, signal)) *
         SiPerUnit(signal.target, signal.unit).value_or(1.0);
}

odometry::ImuMeasurement DecodeImu(const CanMessageSpec& spec, const CanFrame& frame) {
  odometry::ImuMeasurement imu;
  imu.stamp = frame.stamp;
  const std::span<const std::uint8_t> payload(frame.data.data(), frame.length);
  for (const CanSignal& signal : spec.signals) {
    if (IsImuTarget(signal.target)) SetImuField(signal.target, SiValue(signal, payload), &imu);
  }
  return imu;
}

odometry::WheelOdometryMeasurement DecodeWheel(const CanMessageSpec& spec, const CanFrame& frame) {
  odometry::WheelOdometryMeasurement wheel;
  wheel.stamp = frame.stamp;
  const std::span<const std::uint8_t> payload(frame.data.data(), frame.length);
  for (const CanSignal& signal : spec.signals) {
    if (IsTickTarget(signal.target)) {
      SetWheelTicks(signal.target, ExtractRaw(payload, signal), &wheel);
    } else if (IsWheelTarget(signal.target)) {
      SetWheelField(signal.target, SiValue(signal, payload), &wheel);
    }
  }
  return wheel;
}

}  // namespace

CanMessageDecoder::CanMessageDecoder(CanMessageMap map)
    : map_(std::move(map)), received_(map_.messages.size(), 0), last_stamp_(map_.messages.size()) {
  assert(map_.Validate().empty());
}

const CanMessageSpec* CanMessageDecoder::Accept(const CanFrame& frame) {
  if (frame.error) {
    ++stats_.error_frames;
    return nullptr;
  }
  if (frame.remote) {
    ++stats_.remote;
    return nullptr;
  }
  const CanMessageSpec* spec = map_.Find(frame.id, frame.extended);
  if (spec == nullptr) {
    ++stats_.unknown_id;
  } else if (spec->fd != frame.fd) {
    ++stats_.wrong_format;
    spec = nullptr;
  } else if (frame.length != spec->length) {
    ++stats_.bad_length;
    spec = nullptr;
  }
  return spec;
}

CanMeasurement CanMessageDecoder::Decode(const CanFrame& frame) {
  ++stats_.frames;
  const CanMessageSpec* spec = Accept(frame);
  if (spec == nullptr) return std::monostate{};
  const auto index = static_cast<std::size_t>(spec - map_.messages.data());
  ++received_[index];
  if (!last_stamp_[index] || frame.stamp > *last_stamp_[index]) last_stamp_[index] = frame.stamp;
  if (spec->Kind() == MessageKind::kImu) {
    ++stats_.imu;
    return DecodeImu(*spec, frame);
  }
  ++stats_.wheel;
  return DecodeWheel(*spec, frame);
}

std::vector<CanMessageStatus> CanMessageDecoder::Status(SensorTime now) const {
  std::vector<CanMessageStatus> status;
  status.reserve(map_.messages.size());
  for (std::size_t i = 0; i < map_.messages.size(); ++i) {
    const bool timed_out = !last_stamp_[i] || ToSeconds(now - *last_stamp_[i]) > map_.messages[i].timeout_s;
    status.push_back(CanMessageStatus{map_.messages[i].name, received_[i], last_stamp_[i], timed_out});
  }
  return status;
}

bool CanMessageDecoder::AnyTimedOut(SensorTime now) const {
  for (const CanMessageStatus& message : Status(now)) {
    if (message.timed_out) return true;
  }
  return false;
}

}  // namespace wsdf::can
