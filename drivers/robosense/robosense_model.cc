#include "drivers/robosense/robosense_model.h"

namespace wsdf::robosense {
namespace {

RoboSenseModelConstants MakeRs16() {
  RoboSenseModelConstants c;
  c.model = RoboSenseModel::kRs16;
  c.msop_id = {0x55, 0xAA, 0x05, 0x0A, 0x5A, 0xA5, 0x50, 0xA0};
  c.msop_id_bytes = 8;
  c.distance_unit_m = 0.005;  // Current firmware; older firmware 0.01 (chosen from the DIFOP).
  c.min_valid_range_m = 0.4;
  c.max_valid_range_m = 230.0;
  c.lens_rx_m = 0.03825;
  c.lens_rz_m = 0.0;
  c.sequence_us = 55.5;
  c.single_block_duration_us = 2 * 55.5;
  c.single_block_azimuth_span_us = 2 * 55.5;
  // 16 firings 2.8 us apart per sequence; records 16..31 are the next sequence (§1.3).
  for (std::size_t j = 0; j < kRecordsPerBlock; ++j) {
    c.firing_us[j] =
        static_cast<double>(j / kLaserCount) * c.sequence_us + static_cast<double>(j % kLaserCount) * 2.8;
  }
  // Nominal -15..+15 deg in 2 deg steps, internal order of §1.6.
  c.default_vertical_deg = {-15, -13, -11, -9, -7, -5, -3, -1, 15, 13, 11, 9, 7, 5, 3, 1};
  c.default_horizontal_cdeg = {};
  return c;
}

RoboSenseModelConstants MakeHelios16P() {
  RoboSenseModelConstants c;
  c.model = RoboSenseModel::kHelios16P;
  c.msop_id = {0x55, 0xAA, 0x05, 0x5A, 0, 0, 0, 0};
  c.msop_id_bytes = 4;
  c.distance_unit_m = 0.0025;
  c.min_valid_range_m = 0.1;
  c.max_valid_range_m = 180.0;
  c.lens_rx_m = 0.03498;
  c.lens_rz_m = 0.0;
  c.sequence_us = 55.56;
  // rs_driver / nebula step Helios-16P blocks by 55.56 us but interpolate azimuths over 2 x 55.56 us
  // (records 16..31 fire 55.56 us after 0..15); the decoder follows them to match their clouds.
  c.single_block_duration_us = 55.56;
  c.single_block_azimuth_span_us = 2 * 55.56;
  // rs_driver / nebula Helios-16P firing table (us), records 0..31.
  c.firing_us = {0.00,  3.15,  6.30,  9.45,  13.26, 17.08, 20.56, 23.71, 26.53, 27.77, 31.49,
                 32.73, 36.46, 38.94, 41.42, 43.91, 55.56, 58.70, 61.85, 65.00, 68.82, 72.64,
                 76.12, 79.27, 82.08, 83.32, 87.05, 88.29, 92.01, 94.50, 96.98, 99.46};
  // There is no published nominal table: the defaults are the angles the DIFOP of the real unit in
  // tests/data/robosense/helios16p.pcap carries (nebula's RobosenseHelios16P.csv lists the same).
  c.default_vertical_deg = {14.94, 13.03, 10.92, 8.90,  6.96,  5.46,  3.98,  2.67,
                            1.33,  0.0,   -1.33, -2.67, -3.96, -5.23, -6.63, -8.01};
  c.default_horizontal_cdeg = {-405, 361, -400, 358, -397, 356, -396, 355,
                               -395, 355, -395, 355, -396, 356, -397, 357};
  return c;
}

}  // namespace

const RoboSenseModelConstants& ModelConstants(RoboSenseModel model) {
  static const RoboSenseModelConstants kRs16 = MakeRs16();
  static const RoboSenseModelConstants kHelios = MakeHelios16P();
  return model == RoboSenseModel::kRs16 ? kRs16 : kHelios;
}

std::optional<RoboSenseModel> ParseModelName(std::string_view name) {
  if (name == "rs16") return RoboSenseModel::kRs16;
  if (name == "helios16p") return RoboSenseModel::kHelios16P;
  return std::nullopt;
}

std::string_view ModelName(RoboSenseModel model) {
  return model == RoboSenseModel::kRs16 ? "rs16" : "helios16p";
}

}  // namespace wsdf::robosense
