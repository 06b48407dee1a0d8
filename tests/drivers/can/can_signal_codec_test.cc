#include "drivers/can/can_signal_codec.h"

#include <array>
#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

namespace wsdf::can {
namespace {

CanSignal Signal(unsigned start_bit, unsigned length_bits, ByteOrder order, bool is_signed = false,
                 double factor = 1.0, double offset = 0.0) {
  CanSignal signal;
  signal.name = "s";
  signal.start_bit = start_bit;
  signal.length_bits = length_bits;
  signal.byte_order = order;
  signal.is_signed = is_signed;
  signal.factor = factor;
  signal.offset = offset;
  return signal;
}

constexpr ByteOrder kIntel = ByteOrder::kLittleEndian;
constexpr ByteOrder kMotorola = ByteOrder::kBigEndian;

TEST(CanSignalCodecTest, IntelSixteenBitsAreLittleEndian) {
  const std::array<std::uint8_t, 8> data{0x00, 0x7D, 0, 0, 0, 0, 0, 0};
  // J1939 ARI: raw 0x7D00 = 32000 -> 32000 / 128 - 250 = 0 deg/s.
  const CanSignal rate = Signal(0, 16, kIntel, false, 1.0 / 128.0, -250.0);
  EXPECT_EQ(ExtractRaw(data, rate), 0x7D00u);
  EXPECT_DOUBLE_EQ(RawToPhysical(rate, 0x7D00), 0.0);
  EXPECT_DOUBLE_EQ(RawToPhysical(rate, 0x7E00), 2.0);  // 32256 / 128 - 250.
}

TEST(CanSignalCodecTest, IntelSignalAcrossANibbleBoundary) {
  // Start bit 4 (LSB = bit 4 of byte 0), 8 bits: high nibble of byte 0 (0xA) is the low nibble,
  // low nibble of byte 1 (0xD) the high nibble -> 0xDA.
  const std::array<std::uint8_t, 2> data{0xAB, 0xCD};
  EXPECT_EQ(ExtractRaw(data, Signal(4, 8, kIntel)), 0xDAu);
  EXPECT_EQ(ExtractRaw(data, Signal(0, 16, kIntel)), 0xCDABu);
  EXPECT_EQ(ExtractRaw(data, Signal(9, 3, kIntel)), 0x6u);  // Byte 1 bits 9..11 of 0xCD = 110b.
}

TEST(CanSignalCodecTest, MotorolaStartBitIsTheMsbInSawtoothNumbering) {
  const std::array<std::uint8_t, 2> whole{0x12, 0x34};
  EXPECT_EQ(ExtractRaw(whole, Signal(7, 16, kMotorola)), 0x1234u);
  // MSB at bit 3 of byte 0: byte 0 bits 3..0 (0xA), then byte 1 bits 7..4 (0xB) -> 0xAB.
  const std::array<std::uint8_t, 2> split{0x0A, 0xB0};
  EXPECT_EQ(ExtractRaw(split, Signal(3, 8, kMotorola)), 0xABu);
  // 12 bits from bit 7: all of byte 0 then the high nibble of byte 1.
  const std::array<std::uint8_t, 2> twelve{0xAB, 0xC0};
  EXPECT_EQ(ExtractRaw(twelve, Signal(7, 12, kMotorola)), 0xABCu);
  // A 4-bit signal inside one byte: bits 5..2 of 0b0011'0100 = 1101b.
  const std::array<std::uint8_t, 1> inner{0x34};
  EXPECT_EQ(ExtractRaw(inner, Signal(5, 4, kMotorola)), 0xDu);
}

TEST(CanSignalCodecTest, MotorolaSignalInLaterBytes) {
  // Start bit 23 = bit 7 of byte 2; 16 bits = bytes 2..3 big-endian.
  const std::array<std::uint8_t, 4> data{0x00, 0x00, 0xFE, 0x0C};
  EXPECT_EQ(ExtractRaw(data, Signal(23, 16, kMotorola)), 0xFE0Cu);
  EXPECT_DOUBLE_EQ(RawToPhysical(Signal(23, 16, kMotorola, true), 0xFE0C), -500.0);
}

TEST(CanSignalCodecTest, SignedValuesAreTwosComplementThenScaled) {
  const std::array<std::uint8_t, 2> data{0xFF, 0x0F};
  const CanSignal signal = Signal(0, 12, kIntel, true, 0.5, 10.0);
  EXPECT_EQ(ExtractRaw(data, signal), 0xFFFu);
  EXPECT_DOUBLE_EQ(RawToPhysical(signal, 0xFFF), 9.5);     // -1 * 0.5 + 10.
  EXPECT_DOUBLE_EQ(RawToPhysical(signal, 0x800), -1014);   // -2048 * 0.5 + 10.
  EXPECT_DOUBLE_EQ(RawToPhysical(signal, 0x7FF), 1033.5);  // 2047 * 0.5 + 10.
  EXPECT_DOUBLE_EQ(RawToPhysical(Signal(0, 64, kIntel, true), ~std::uint64_t{0}), -1.0);
}

TEST(CanSignalCodecTest, InsertWritesOnlyTheSignalBits) {
  std::array<std::uint8_t, 2> intel{0xFF, 0xFF};
  InsertRaw(intel, Signal(4, 8, kIntel), 0x00);
  EXPECT_EQ(intel[0], 0x0F);
  EXPECT_EQ(intel[1], 0xF0);
  std::array<std::uint8_t, 2> motorola{0x00, 0x00};
  InsertRaw(motorola, Signal(3, 8, kMotorola), 0xAB);
  EXPECT_EQ(motorola[0], 0x0A);
  EXPECT_EQ(motorola[1], 0xB0);
}

TEST(CanSignalCodecTest, InsertThenExtractRoundTripsEveryLayout) {
  for (const ByteOrder order : {kIntel, kMotorola}) {
    for (unsigned length = 1; length <= 64; length += 7) {
      for (unsigned start = 0; start < 64; start += 5) {
        if (!SignalFits(start, length, order, 8)) continue;
        const CanSignal signal = Signal(start, length, order);
        const std::uint64_t value = 0xA5C3'96F0'1E2D'4B87ull & (length == 64 ? ~0ull : (1ull << length) - 1);
        std::array<std::uint8_t, 8> data{};
        InsertRaw(data, signal, value);
        EXPECT_EQ(ExtractRaw(data, signal), value) << "start " << start << " length " << length;
      }
    }
  }
}

TEST(CanSignalCodecTest, FitsChecksBothOrders) {
  EXPECT_TRUE(SignalFits(56, 8, kIntel, 8));
  EXPECT_FALSE(SignalFits(57, 8, kIntel, 8));
  EXPECT_TRUE(SignalFits(7, 64, kMotorola, 8));
  EXPECT_FALSE(SignalFits(0, 2, kMotorola, 1));  // LSB would be bit 15 (byte 1).
  EXPECT_TRUE(SignalFits(0, 2, kMotorola, 2));
  EXPECT_FALSE(SignalFits(0, 0, kIntel, 8));
  EXPECT_FALSE(SignalFits(64, 1, kIntel, 8));
}

TEST(CanSignalCodecTest, PhysicalToRawRoundsAndRejectsOutOfRange) {
  const CanSignal rate = Signal(0, 16, kIntel, false, 1.0 / 128.0, -250.0);
  EXPECT_EQ(*PhysicalToRaw(rate, 0.0), 0x7D00u);
  EXPECT_EQ(*PhysicalToRaw(rate, 0.004), 0x7D01u);  // 0.512 counts rounds up.
  EXPECT_FALSE(PhysicalToRaw(rate, -250.1).has_value());
  EXPECT_FALSE(PhysicalToRaw(rate, 262.0).has_value());
  EXPECT_FALSE(PhysicalToRaw(rate, std::nan("")).has_value());
  const CanSignal speed = Signal(7, 16, kMotorola, true);
  EXPECT_EQ(*PhysicalToRaw(speed, -500.0), 0xFE0Cu);
  EXPECT_EQ(*PhysicalToRaw(speed, -32768.0), 0x8000u);
  EXPECT_FALSE(PhysicalToRaw(speed, 32768.0).has_value());
}

TEST(CanSignalCodecTest, PhysicalToRawSaturatingClampsToTheSignalRange) {
  const CanSignal rate = Signal(0, 16, kIntel, false, 1.0 / 128.0, -250.0);
  bool saturated = false;
  EXPECT_EQ(*PhysicalToRawSaturating(rate, 0.004, &saturated), 0x7D01u);
  EXPECT_FALSE(saturated);
  EXPECT_EQ(*PhysicalToRawSaturating(rate, 407.18, &saturated), 0xFFFFu);  // 261.99 deg/s, the top.
  EXPECT_TRUE(saturated);
  saturated = false;
  EXPECT_EQ(*PhysicalToRawSaturating(rate, -300.0, &saturated), 0x0000u);  // -250 deg/s, the bottom.
  EXPECT_TRUE(saturated);
  EXPECT_FALSE(PhysicalToRawSaturating(rate, std::nan(""), &saturated).has_value());
  const CanSignal speed = Signal(7, 16, kMotorola, true);
  saturated = false;
  EXPECT_EQ(*PhysicalToRawSaturating(speed, 32767.0, &saturated), 0x7FFFu);
  EXPECT_FALSE(saturated);
  EXPECT_EQ(*PhysicalToRawSaturating(speed, 1e300, &saturated), 0x7FFFu);
  EXPECT_TRUE(saturated);
  EXPECT_EQ(*PhysicalToRawSaturating(speed, -1e300, &saturated), 0x8000u);
  const CanSignal tiny_factor = Signal(0, 64, kIntel, true, 1e-300, 0.0);
  EXPECT_EQ(*PhysicalToRawSaturating(tiny_factor, 1e10, &saturated), 9200000000000000000u);  // count = inf.
}

}  // namespace
}  // namespace wsdf::can
