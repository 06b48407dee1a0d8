// Fuzzes the strict YAML loader of the CAN message map; a map that loads is then exercised by decoding
// a frame of each message built from the input bytes and encoding the result back.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "daemon/config/can_config_loader.h"
#include "drivers/can/can_message_decoder.h"
#include "drivers/can/can_message_encoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> errors;
  const std::optional<wsdf::CanConfig> config = wsdf::ParseCanConfig(text, &errors);
  if (!config) return 0;
  wsdf::can::CanMessageDecoder decoder(config->map);
  const wsdf::can::CanMessageEncoder encoder(config->map);
  std::string error;
  for (const wsdf::can::CanMessageSpec& spec : config->map.messages) {
    wsdf::can::CanFrame frame;
    frame.id = spec.id;
    frame.extended = spec.extended;
    frame.fd = spec.fd;
    frame.length = static_cast<std::uint8_t>(spec.length);
    for (std::size_t i = 0; i < spec.length; ++i) frame.data[i] = size > 0 ? data[i % size] : 0;
    const wsdf::can::CanMeasurement measurement = decoder.Decode(frame);
    if (const auto* imu = std::get_if<wsdf::odometry::ImuMeasurement>(&measurement)) {
      (void)encoder.Encode(spec.name, *imu, &error);
    } else if (const auto* wheel = std::get_if<wsdf::odometry::WheelOdometryMeasurement>(&measurement)) {
      (void)encoder.Encode(spec.name, *wheel, &error);
    }
  }
  return 0;
}
