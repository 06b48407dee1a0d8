#include "tools/synth/rs16_recording_synthesiser.h"

#include <filesystem>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace wsdf::synth {
namespace {

LaserScan WallScan(double t_s) {
  LaserScan scan;
  scan.stamp = SensorTimeFromSeconds(t_s);
  scan.angle_min_rad = -std::numbers::pi / 2;
  scan.angle_increment_rad = std::numbers::pi / 360.0;
  scan.range_max_m = 81.91;
  scan.ranges_m.assign(361, 4.0f);
  scan.ranges_m[10] = 81.91f;  // no return
  return scan;
}

class Rs16RecordingSynthesiserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("wsdf_rs16_synth_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".pcap");
    std::string error;
    writer_ = PcapWriter::Open(path_.string(), PcapWriterOptions{}, &error);
    ASSERT_NE(writer_, nullptr) << error;
  }
  void TearDown() override {
    writer_.reset();
    std::filesystem::remove(path_);
  }
  std::filesystem::path path_;
  std::unique_ptr<PcapWriter> writer_;
};

TEST_F(Rs16RecordingSynthesiserTest, WritesPacketsAtTheRs16RateAndADifopPerSecond) {
  Rs16RecordingSynthesiser synth(Rs16SynthOptions{});
  std::string error;
  ASSERT_TRUE(synth.Write({WallScan(1e9), WallScan(1e9 + 2.0)}, writer_.get(), &error)) << error;
  // 2 s at one packet per 12 × 111 µs, plus the packet at t0.
  EXPECT_EQ(synth.stats().msop_packets, static_cast<std::uint64_t>(2.0 / 1.332e-3) + 1);
  // With the first packets at or after 0 s and 1 s; the last packet starts just before 2 s.
  EXPECT_EQ(synth.stats().difop_packets, 2u);
  EXPECT_EQ(synth.stats().rotations, 21u);  // 10 Hz, starting at azimuth 0
  EXPECT_GT(synth.stats().wall_returns, 0u);
  EXPECT_GT(synth.stats().floor_returns + synth.stats().ceiling_returns, 0u);
  EXPECT_GT(synth.stats().no_returns, 0u);  // the back half
  EXPECT_EQ(writer_->packets_written(), synth.stats().msop_packets + synth.stats().difop_packets);
}

TEST_F(Rs16RecordingSynthesiserTest, RejectsEmptyAndUnorderedScans) {
  Rs16RecordingSynthesiser synth(Rs16SynthOptions{});
  std::string error;
  EXPECT_FALSE(synth.Write({}, writer_.get(), &error));
  EXPECT_NE(error, "");
  error.clear();
  EXPECT_FALSE(synth.Write({WallScan(10.0), WallScan(9.0)}, writer_.get(), &error));
  EXPECT_NE(error.find("time order"), std::string::npos);
  LaserScan no_beams = WallScan(11.0);
  no_beams.ranges_m.clear();
  EXPECT_FALSE(synth.Write({WallScan(10.0), no_beams}, writer_.get(), &error));
  EXPECT_NE(error.find("no beams"), std::string::npos);
  LaserScan zero_increment = WallScan(11.0);
  zero_increment.angle_increment_rad = 0.0;
  EXPECT_FALSE(synth.Write({WallScan(10.0), zero_increment}, writer_.get(), &error));
  EXPECT_EQ(writer_->packets_written(), 0u);
}

TEST_F(Rs16RecordingSynthesiserTest, InvalidRangesAreNoWall) {
  LaserScan scan = WallScan(1e9);
  for (float& r : scan.ranges_m) r = -1.0f;
  scan.ranges_m[180] = std::numeric_limits<float>::quiet_NaN();
  scan.ranges_m[181] = std::numeric_limits<float>::infinity();
  LaserScan later = scan;
  later.stamp = SensorTimeFromSeconds(1e9 + 0.2);
  Rs16RecordingSynthesiser synth(Rs16SynthOptions{});
  std::string error;
  ASSERT_TRUE(synth.Write({scan, later}, writer_.get(), &error)) << error;
  EXPECT_EQ(synth.stats().wall_returns, 0u);  // negative, NaN and inf ranges are "no wall"
  EXPECT_GT(synth.stats().floor_returns, 0u);
}

TEST(Rs16SynthOptionsTest, RejectsBadValues) {
  auto with = [](auto change) {
    Rs16SynthOptions options;
    change(options);
    return options.Validate();
  };
  EXPECT_EQ(Rs16SynthOptions{}.Validate(), "");
  EXPECT_NE(with([](auto& o) { o.rpm = 450; }), "");
  EXPECT_NE(with([](auto& o) { o.world.mount_height_m = -1.0; }), "");
  EXPECT_NE(with([](auto& o) { o.beam_boundary_guard_deg = 0.5; }), "");
  EXPECT_NE(with([](auto& o) { o.difop_interval_s = 0.0; }), "");
  EXPECT_NE(with([](auto& o) { o.temperature_c = 1000.0f; }), "");
}

}  // namespace
}  // namespace wsdf::synth
