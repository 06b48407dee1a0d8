#include "core/common/clock_mapper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>

namespace wsdf {
namespace {

constexpr double kHost0_s = 1.8e9;     // a host clock of 2027
constexpr double kDevice0_s = 1.13e9;  // a LiDAR clock (or a log) of 2005

SensorTime At(double seconds) { return SensorTimeFromSeconds(seconds); }

/// Feeds `count` pairs every `step_s` of host time from `t0_s`: device = kDevice0_s + offset + rate * dt.
/// Returns the mean receive delay, s.
double Feed(ClockMapper* mapper, double t0_s, int count, double step_s, double offset_s, double rate,
            double jitter_s = 0.0, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> delay(0.0, jitter_s);
  double previous_host = 0.0, delay_sum = 0.0;
  for (int i = 0; i < count; ++i) {
    const double dt = t0_s + step_s * i;
    // The host receives the packet late by a random delay, in order (a FIFO socket); its own stamp is exact.
    const double host = std::max(previous_host, dt + (jitter_s > 0.0 ? delay(rng) : 0.0));
    previous_host = host;
    delay_sum += host - dt;
    mapper->AddSample(At(kHost0_s + host), At(kDevice0_s + offset_s + rate * dt));
  }
  return delay_sum / count;
}

double MappedSeconds(ClockMapper* mapper, double host_s) {
  const std::optional<SensorTime> t = mapper->Map(At(host_s));
  EXPECT_TRUE(t.has_value());
  return t ? ToSeconds(*t) : 0.0;
}

TEST(ClockMapperTest, ConstantOffsetIsRecovered) {
  ClockMapper mapper{ClockMapperOptions{}};
  Feed(&mapper, 0.0, 200, 0.012, 0.0, 1.0);
  ASSERT_TRUE(mapper.fit());
  EXPECT_NEAR(mapper.fit()->rate, 1.0, 1e-6);
  // A CAN frame received between two packets maps into the device clock.
  EXPECT_NEAR(MappedSeconds(&mapper, kHost0_s + 1.2345), kDevice0_s + 1.2345, 1e-5);
  EXPECT_EQ(mapper.stats().mapped, 1U);
}

TEST(ClockMapperTest, RateOfAReplayAtFourTimesIsRecovered) {
  ClockMapper mapper{ClockMapperOptions{}};
  // Host seconds pass while 4 device seconds do: the log replayed at 4x.
  Feed(&mapper, 0.0, 300, 0.012, 0.0, 4.0);
  ASSERT_TRUE(mapper.fit());
  EXPECT_NEAR(mapper.fit()->rate, 4.0, 1e-6);
  EXPECT_NEAR(MappedSeconds(&mapper, kHost0_s + 3.0), kDevice0_s + 12.0, 1e-5);
  // Extrapolation a little past the newest pair (CAN arrives between packets).
  EXPECT_NEAR(MappedSeconds(&mapper, kHost0_s + 3.6 + 0.1), kDevice0_s + 4.0 * 3.7, 1e-5);
}

TEST(ClockMapperTest, ReceiveJitterAveragesOut) {
  ClockMapperOptions options;
  ClockMapper mapper{options};
  // Up to 70 ms late, as measured on the loaded machine; 10 s of packets every 1.2 ms.
  const double mean_delay_s = Feed(&mapper, 0.0, 8400, 0.0012, 0.0, 2.0, 0.070, 7);
  ASSERT_TRUE(mapper.fit());
  EXPECT_NEAR(mapper.fit()->rate, 2.0, 0.01);
  // The mean delay stays in the offset (no clock can tell it from an offset); around it the mapping is
  // within a millisecond, though single receive times are off by up to 70 ms (140 ms of device time).
  const double mapped = MappedSeconds(&mapper, kHost0_s + 5.0 + mean_delay_s);
  EXPECT_NEAR(mapped, kDevice0_s + 10.0, 0.002);
  EXPECT_GT(mapper.stats().thinned, 0U);
  EXPECT_EQ(mapper.stats().resets, 0U);
}

TEST(ClockMapperTest, AJumpOfTheDeviceClockRestartsTheFit) {
  ClockMapperOptions options;
  ClockMapper mapper{options};
  Feed(&mapper, 0.0, 200, 0.02, 0.0, 1.0);  // 4 s
  ASSERT_TRUE(mapper.fit());
  // The device clock steps forward by 5 s (a PTP step, or a new log segment).
  Feed(&mapper, 4.0, 200, 0.02, 5.0, 1.0);
  EXPECT_EQ(mapper.stats().resets, 1U);
  // Confirmed once the outliers span jump_confirm_span_s (0.1 s: 6 pairs 20 ms apart), not before.
  EXPECT_GE(mapper.stats().outliers, options.jump_confirm_samples);
  EXPECT_GE(mapper.stats().outliers, 6U);
  EXPECT_LE(mapper.stats().outliers, 7U);
  ASSERT_TRUE(mapper.fit());
  EXPECT_NEAR(MappedSeconds(&mapper, kHost0_s + 7.5), kDevice0_s + 12.5, 1e-5);
}

TEST(ClockMapperTest, ASingleOutlierDoesNotRestartTheFit) {
  ClockMapper mapper{ClockMapperOptions{}};
  Feed(&mapper, 0.0, 200, 0.02, 0.0, 1.0);
  mapper.AddSample(At(kHost0_s + 4.5), At(kDevice0_s + 3.0));  // received 1.5 s late
  Feed(&mapper, 4.6, 10, 0.02, 0.0, 1.0);
  EXPECT_EQ(mapper.stats().outliers, 1U);
  EXPECT_EQ(mapper.stats().resets, 0U);
  EXPECT_NEAR(MappedSeconds(&mapper, kHost0_s + 4.8), kDevice0_s + 4.8, 1e-5);
}

TEST(ClockMapperTest, ABurstOfLatePairsDoesNotRestartTheFit) {
  ClockMapper mapper{ClockMapperOptions{}};
  Feed(&mapper, 0.0, 200, 0.02, 0.0, 1.0);  // 4 s
  // The sender stalled for 0.4 s and then sent what it owed at once: 20 pairs received within 4 ms,
  // each up to 0.4 s later than the line predicts (far more than jump_threshold_s).
  for (int i = 0; i < 20; ++i)
    mapper.AddSample(At(kHost0_s + 4.4 + 0.0002 * i), At(kDevice0_s + 4.0 + 0.02 * i));
  Feed(&mapper, 4.41, 50, 0.02, 0.0, 1.0);  // on time again
  EXPECT_GE(mapper.stats().outliers, 3U);
  EXPECT_EQ(mapper.stats().resets, 0U);
  // The mapping goes on (no hold for a new fit). The late pairs within jump_threshold_s were kept and pull
  // the line by ~16 ms until the window forgets them.
  EXPECT_NEAR(MappedSeconds(&mapper, kHost0_s + 5.0), kDevice0_s + 5.0, 0.025);
}

TEST(ClockMapperTest, TooFewSamplesGiveNoMapping) {
  ClockMapperOptions options;
  ClockMapper mapper{options};
  EXPECT_FALSE(mapper.Map(At(kHost0_s)));
  // Enough pairs but not the span.
  Feed(&mapper, 0.0, static_cast<int>(options.min_samples) + 5, 0.015, 0.0, 1.0);
  EXPECT_FALSE(mapper.fit());
  EXPECT_FALSE(mapper.Map(At(kHost0_s + 0.1)));
  EXPECT_EQ(mapper.stats().unmapped_no_fit, 2U);
  Feed(&mapper, 0.5, 10, 0.015, 0.0, 1.0);
  EXPECT_TRUE(mapper.fit());
}

TEST(ClockMapperTest, AStaleFitGivesNoMapping) {
  ClockMapperOptions options;
  ClockMapper mapper{options};
  Feed(&mapper, 0.0, 200, 0.02, 0.0, 1.0);  // newest pair at 3.98 s
  EXPECT_FALSE(mapper.Map(At(kHost0_s + 3.98 + options.max_extrapolation_s + 0.1)));
  EXPECT_EQ(mapper.stats().unmapped_stale, 1U);
}

TEST(ClockMapperTest, OldPairsAreRejectedAndTheWindowSlides) {
  ClockMapperOptions options;
  options.window_s = 2.0;
  ClockMapper mapper{options};
  Feed(&mapper, 0.0, 100, 0.02, 0.0, 1.0);
  mapper.AddSample(At(kHost0_s + 0.5), At(kDevice0_s + 0.5));
  EXPECT_EQ(mapper.stats().rejected, 1U);
  // The rate changes slowly (a replay sped up): the window follows it.
  Feed(&mapper, 2.0, 300, 0.02, 0.0, 1.0);
  ASSERT_TRUE(mapper.fit());
  EXPECT_LE(mapper.fit()->samples, 101U);
}

TEST(ClockMapperTest, InvalidOptionsAreNamed) {
  ClockMapperOptions options;
  options.min_samples = 1;
  EXPECT_NE(options.Validate().find("min_samples"), std::string::npos);
  options = ClockMapperOptions{};
  options.min_span_s = options.window_s;
  EXPECT_NE(options.Validate().find("min_span_s"), std::string::npos);
  options = ClockMapperOptions{};
  options.jump_confirm_span_s = -1.0;
  EXPECT_NE(options.Validate().find("jump_confirm_span_s"), std::string::npos);
  EXPECT_EQ(ClockMapperOptions{}.Validate(), "");
}

}  // namespace
}  // namespace wsdf
