#include "drivers/can/can_message_encoder.h"

#include <cassert>
#include <functional>
#include <span>
#include <utility>

#include "drivers/can/can_measurement_fields.h"
#include "drivers/can/can_signal_codec.h"

namespace wsdf::can {
namespace {

CanFrame EmptyFrame(const CanMessageSpec& spec, SensorTime stamp) {
  CanFrame frame;
  frame.id = spec.id;
  frame.extended = spec.extended;
  frame.fd = spec.fd;
  frame.length = static_cast<std::uint8_t>(spec.length);
  frame.stamp = stamp;
  return frame;
}

/// Encodes every signal; `raw_for` yields a signal's raw bits or nullopt with `*error` set.
std::optional<CanFrame> Fill(const CanMessageSpec& spec, SensorTime stamp,
                             const std::function<std::optional<std::uint64_t>(const CanSignal&)>& raw_for,
                             std::string* error) {
  CanFrame frame = EmptyFrame(spec, stamp);
  const std::span<std::uint8_t> payload(frame.data.data(), frame.length);
  for (const CanSignal& signal : spec.signals) {
    const std::optional<std::uint64_t> raw = signal.target == SignalTarget::kNone ? 0 : raw_for(signal);
    if (!raw) {
      *error = "message '" + spec.name + "', signal '" + signal.name + "': " + *error;
      return std::nullopt;
    }
    InsertRaw(payload, signal, *raw);
  }
  return frame;
}

}  // namespace

CanMessageEncoder::CanMessageEncoder(CanMessageMap map, OutOfRangePolicy out_of_range)
    : map_(std::move(map)), out_of_range_(out_of_range) {
  assert(map_.Validate().empty());
}

std::optional<std::uint64_t> CanMessageEncoder::RawFromSi(const CanSignal& signal,
                                                          std::optional<double> value_si, std::string* error,
                                                          std::vector<std::string>* saturated) const {
  if (!value_si) {
    *error = "the measurement has no " + std::string(SignalTargetName(signal.target));
    return std::nullopt;
  }
  const double physical = *value_si / SiPerUnit(signal.target, signal.unit).value_or(1.0);
  std::optional<std::uint64_t> raw;
  if (out_of_range_ == OutOfRangePolicy::kSaturate) {
    bool clipped = false;
    raw = PhysicalToRawSaturating(signal, physical, &clipped);
    if (clipped && saturated != nullptr) saturated->push_back(signal.name);
  } else {
    raw = PhysicalToRaw(signal, physical);
  }
  if (!raw) *error = "value " + std::to_string(physical) + " " + signal.unit + " does not fit the signal";
  return raw;
}

const CanMessageSpec* CanMessageEncoder::FindMessage(const std::string& name, MessageKind kind,
                                                     std::string* error) const {
  const CanMessageSpec* spec = map_.FindByName(name);
  if (spec == nullptr) {
    *error = "no message named '" + name + "' in the map";
  } else if (spec->Kind() != kind) {
    *error = "message '" + name + "' is not an " + (kind == MessageKind::kImu ? "IMU" : "wheel") + " message";
    spec = nullptr;
  }
  return spec;
}

std::optional<CanFrame> CanMessageEncoder::Encode(const std::string& message_name,
                                                  const odometry::ImuMeasurement& imu, std::string* error,
                                                  std::vector<std::string>* saturated) const {
  const CanMessageSpec* spec = FindMessage(message_name, MessageKind::kImu, error);
  if (spec == nullptr) return std::nullopt;
  return Fill(
      *spec, imu.stamp,
      [&](const CanSignal& signal) {
        return RawFromSi(signal, GetImuField(imu, signal.target), error, saturated);
      },
      error);
}

std::optional<CanFrame> CanMessageEncoder::Encode(const std::string& message_name,
                                                  const odometry::WheelOdometryMeasurement& wheel,
                                                  std::string* error,
                                                  std::vector<std::string>* saturated) const {
  const CanMessageSpec* spec = FindMessage(message_name, MessageKind::kWheel, error);
  if (spec == nullptr) return std::nullopt;
  return Fill(
      *spec, wheel.stamp,
      [&](const CanSignal& signal) -> std::optional<std::uint64_t> {
        if (!IsTickTarget(signal.target)) {
          return RawFromSi(signal, GetWheelField(wheel, signal.target), error, saturated);
        }
        const std::optional<std::uint64_t> ticks = GetWheelTicks(wheel, signal.target);
        if (!ticks) *error = "the measurement has no " + std::string(SignalTargetName(signal.target));
        return ticks;  // InsertRaw keeps the low length_bits bits: the counter wraps.
      },
      error);
}

}  // namespace wsdf::can
