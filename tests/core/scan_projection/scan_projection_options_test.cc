#include "core/scan_projection/scan_projection_options.h"

#include <limits>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(ScanProjectionOptionsTest, DefaultsAreValid) { EXPECT_EQ(ScanProjectionOptions{}.Validate(), ""); }

TEST(ScanProjectionOptionsTest, RingSelectionNeedsValidRings) {
  ScanProjectionOptions options;
  options.mode = ProjectionMode::kRingSelection;
  options.rings = {};
  EXPECT_NE(options.Validate(), "");
  options.rings = {64};
  EXPECT_NE(options.Validate(), "");
  options.rings = {0, 63};
  EXPECT_EQ(options.Validate(), "");
}

TEST(ScanProjectionOptionsTest, RejectsBadBandBeamsRangesMountAndDeskew) {
  auto with = [](auto change) {
    ScanProjectionOptions options;
    change(options);
    return options.Validate();
  };
  EXPECT_NE(with([](auto& o) { o.z_min_m = 2.0; }), "");
  EXPECT_NE(with([](auto& o) { o.z_max_m = std::numeric_limits<double>::quiet_NaN(); }), "");
  EXPECT_NE(with([](auto& o) { o.beams = 0; }), "");
  EXPECT_NE(with([](auto& o) { o.beams = 100000; }), "");
  EXPECT_NE(with([](auto& o) { o.min_range_m = -1.0; }), "");
  EXPECT_NE(with([](auto& o) { o.max_range_m = 0.1; }), "");
  EXPECT_NE(with([](auto& o) { o.max_range_m = std::numeric_limits<double>::infinity(); }), "");
  EXPECT_NE(with([](auto& o) { o.mount.z_m = std::numeric_limits<double>::quiet_NaN(); }), "");
  EXPECT_NE(with([](auto& o) { o.deskew.pose_sample_interval_s = -0.001; }), "");
  EXPECT_NE(with([](auto& o) { o.deskew.pose_sample_interval_s = 1.0; }), "");
}

TEST(ScanProjectionOptionsTest, ParsesModeNames) {
  EXPECT_EQ(ParseProjectionMode("ring_selection"), ProjectionMode::kRingSelection);
  EXPECT_EQ(ParseProjectionMode("height_band"), ProjectionMode::kHeightBand);
  EXPECT_EQ(ParseProjectionMode("rings"), std::nullopt);
  EXPECT_EQ(ParseProjectionMode(""), std::nullopt);
}

}  // namespace
}  // namespace wsdf
