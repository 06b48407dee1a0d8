// Fuzzes the socket frame image decoder, the message decoder and the bus status tracker with arbitrary
// datagrams, as a CAN_RAW socket (or a hostile peer on a socketpair) could deliver them.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "drivers/can/can_bus_status.h"
#include "drivers/can/can_frame_bytes.h"
#include "drivers/can/can_message_decoder.h"
#include "drivers/can/can_message_encoder.h"

namespace {

wsdf::can::CanMessageMap FuzzMap() {
  using wsdf::can::ByteOrder;
  using wsdf::can::SignalTarget;
  wsdf::can::CanMessageMap map;
  wsdf::can::CanMessageSpec imu{.name = "imu", .id = 0x0CF02AE2, .extended = true, .length = 8};
  imu.signals = {{"z", 32, 16, ByteOrder::kLittleEndian, false, 1.0 / 128, -250.0, "deg/s",
                  SignalTarget::kImuAngularVelocityZ}};
  wsdf::can::CanMessageSpec wheel{.name = "wheel", .id = 0x181, .length = 4};
  wheel.signals = {
      {"l", 7, 16, ByteOrder::kBigEndian, true, 1.0, 0.0, "mm/s", SignalTarget::kWheelLeftSpeed},
      {"t", 23, 16, ByteOrder::kBigEndian, false, 1.0, 0.0, "ticks", SignalTarget::kWheelRightTicks}};
  wsdf::can::CanMessageSpec fd{.name = "fd", .id = 0x100, .fd = true, .length = 64};
  fd.signals = {{"s", 500, 12, ByteOrder::kBigEndian, true, 0.1, 3.0, "km/h", SignalTarget::kWheelSpeed}};
  map.messages = {imu, wheel, fd};
  return map;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static wsdf::can::CanMessageDecoder decoder(FuzzMap());
  static const wsdf::can::CanMessageEncoder encoder(FuzzMap());
  static wsdf::can::CanBusStatusTracker bus;
  std::string error;
  const std::optional<wsdf::can::CanFrame> frame =
      wsdf::can::CanFrameFromBytes(std::span(data, size), &error);
  if (!frame) return 0;
  bus.Update(*frame);
  const wsdf::can::CanMeasurement measurement = decoder.Decode(*frame);
  if (const auto* wheel = std::get_if<wsdf::odometry::WheelOdometryMeasurement>(&measurement)) {
    (void)encoder.Encode(wheel->speed_m_s ? "fd" : "wheel", *wheel, &error);
  }
  (void)wsdf::can::CanFrameToBytes(*frame);
  return 0;
}
