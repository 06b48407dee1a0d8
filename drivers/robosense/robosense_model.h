#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace wsdf::robosense {

/// The RoboSense 16-laser mechanical models this driver understands (PROTOCOLS.md §1, §1.15).
enum class RoboSenseModel { kRs16, kHelios16P };

/// Number of lasers, blocks per packet and records per block shared by both models.
inline constexpr std::size_t kLaserCount = 16;
inline constexpr std::size_t kBlocksPerPacket = 12;
inline constexpr std::size_t kRecordsPerBlock = 32;
inline constexpr std::size_t kPointsPerPacket = kBlocksPerPacket * kRecordsPerBlock;
/// MSOP and DIFOP payload length, bytes.
inline constexpr std::size_t kPacketBytes = 1248;
/// One full turn in the packets' azimuth unit (0.01°).
inline constexpr std::int32_t kCentidegreesPerTurn = 36000;

/// Per-model constants of the wire format and the firing timing. Value type; immutable tables.
///
/// Sources: rs_driver `decoder_RS16.hpp` / `decoder_RSHELIOS_16P.hpp` as summarised in PROTOCOLS.md
/// §1.2–1.7 and §1.15 (no code copied). Times are microseconds, distances metres, angles degrees.
struct RoboSenseModelConstants {
  RoboSenseModel model = RoboSenseModel::kRs16;
  std::array<std::uint8_t, 8> msop_id{};  ///< Leading MSOP bytes; only the first msop_id_bytes count.
  std::size_t msop_id_bytes = 0;
  double distance_unit_m = 0.0;    ///< Metres per distance LSB (RS-16: firmware dependent, §1.2).
  double min_valid_range_m = 0.0;  ///< Sensor's valid range (rs_driver), metres.
  double max_valid_range_m = 0.0;
  double lens_rx_m = 0.0;    ///< Lens-centre offset Rx (§1.7), metres.
  double lens_rz_m = 0.0;    ///< Lens-centre offset Rz, metres.
  double sequence_us = 0.0;  ///< Duration of one 16-laser firing sequence (dual-return block).
  /// Time between block starts in single return (RS-16: two sequences; Helios-16P: one).
  double single_block_duration_us = 0.0;
  /// In single return, record j's azimuth is block azimuth + Δ · firing_j / this (both models: the
  /// two-sequence span, as rs_driver's Rs16SingleReturnBlockIterator).
  double single_block_azimuth_span_us = 0.0;
  std::array<double, kRecordsPerBlock> firing_us{};  ///< Firing offset of each record in a block.
  /// Vertical angle of each laser used until a DIFOP (or an angle file) gives the unit's own, degrees.
  std::array<double, kLaserCount> default_vertical_deg{};
  /// Azimuth offset of each laser used until a DIFOP, 0.01 degree.
  std::array<std::int32_t, kLaserCount> default_horizontal_cdeg{};
};

/// The constants of `model`.
const RoboSenseModelConstants& ModelConstants(RoboSenseModel model);

/// "rs16" or "helios16p" to a model; nullopt for anything else.
std::optional<RoboSenseModel> ParseModelName(std::string_view name);

/// The command-line / config name of `model`.
std::string_view ModelName(RoboSenseModel model);

}  // namespace wsdf::robosense
