// libFuzzer target: arbitrary bytes as an MSOP datagram, for both models, through the decoder alone
// and through the whole driver (frame assembly). Byte 0 selects the model; its bit 1 makes the input
// look like a real packet (id and block flags patched in) so that the fuzzer reaches the block code.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "drivers/robosense/robosense_driver.h"
#include "drivers/robosense/robosense_model.h"
#include "drivers/robosense/robosense_msop_decoder.h"
#include "drivers/robosense/udp_frame_parser.h"

namespace {

using namespace wsdf::robosense;

std::vector<std::uint8_t> MaybePatch(const std::uint8_t* data, std::size_t size, RoboSenseModel model) {
  std::vector<std::uint8_t> bytes(data, data + size);
  if (size == 0 || (data[0] & 0x02) == 0) return bytes;
  bytes.resize(kPacketBytes, 0);
  const RoboSenseModelConstants& constants = ModelConstants(model);
  for (std::size_t i = 0; i < constants.msop_id_bytes; ++i) bytes[i] = constants.msop_id[i];
  for (std::size_t k = 0; k < kBlocksPerPacket; ++k) {
    bytes[42 + 100 * k] = 0xFF;
    bytes[43 + 100 * k] = 0xEE;
    bytes[44 + 100 * k] &= 0x7F;  // Keep most azimuths below 36000.
  }
  return bytes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const RoboSenseModel model =
      size > 0 && (data[0] & 0x01) ? RoboSenseModel::kHelios16P : RoboSenseModel::kRs16;
  const std::vector<std::uint8_t> bytes = MaybePatch(data, size, model);
  RoboSenseMsopDecoder decoder(model);
  DecodedMsopPacket packet;
  decoder.Decode(bytes, &packet);

  RoboSenseDriverOptions options;
  options.model = model;
  options.initial_return_mode = size > 1 && (data[1] & 0x01) ? ReturnMode::kDual : ReturnMode::kStrongest;
  std::size_t points = 0;
  RoboSenseDriver driver(options, [&](wsdf::LidarFrame&& frame) { points += frame.points.size(); });
  for (int i = 0; i < 3; ++i) driver.OnPacket(options.msop_port, bytes, wsdf::SensorTime{});
  driver.Flush();

  wsdf::UdpDatagram datagram;
  wsdf::ParseEthernetUdp(std::span<const std::uint8_t>(data, size), &datagram);
  return 0;
}
