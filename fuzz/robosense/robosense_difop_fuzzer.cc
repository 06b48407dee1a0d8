// libFuzzer target: arbitrary bytes as a DIFOP datagram for both models, decoded alone and applied
// to a driver (calibration, return mode, RPM and unit updates). Byte 0 bit 0 patches in the DIFOP id.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivers/robosense/robosense_difop_decoder.h"
#include "drivers/robosense/robosense_driver.h"
#include "drivers/robosense/robosense_packet_encoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wsdf::robosense;
  std::vector<std::uint8_t> bytes(data, data + size);
  if (size > 0 && (data[0] & 0x01) != 0) {
    bytes.resize(kPacketBytes, 0);
    const std::uint8_t id[8] = {0xA5, 0xFF, 0x00, 0x5A, 0x11, 0x11, 0x55, 0x55};
    for (std::size_t i = 0; i < 8; ++i) bytes[i] = id[i];
  }
  for (RoboSenseModel model : {RoboSenseModel::kRs16, RoboSenseModel::kHelios16P}) {
    RoboSenseDeviceInfo info;
    RoboSenseDifopDecoder(model).Decode(bytes, &info);
    RoboSenseDriverOptions options;
    options.model = model;
    RoboSenseDriver driver(options, nullptr);
    driver.OnPacket(options.difop_port, bytes, wsdf::SensorTime{});
    // An MSOP after the (possibly odd) DIFOP must still decode safely.
    const auto msop = RoboSensePacketEncoder(model).EncodeMsop(MsopPacketContents{});
    driver.OnPacket(options.msop_port, msop, wsdf::SensorTime{});
  }
  return 0;
}
