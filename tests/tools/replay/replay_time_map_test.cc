#include "tools/replay/replay_time_map.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace wsdf::replay {
namespace {

TEST(ReplayTimeMapTest, MapsHostTimeToLogTimeAtTheReplaySpeed) {
  const ReplayTimeMap map{
      .host_t0_ns = 1'800'000'000'000'000'000, .log_t0_ns = 1'134'864'641'000'000'000, .speed = 20.0};
  const SensorTime host = SensorTime(SensorDuration(map.host_t0_ns + 500'000'000));  // 0.5 s later.
  EXPECT_EQ(map.HostToLog(host).time_since_epoch().count(), map.log_t0_ns + 10'000'000'000);
  EXPECT_EQ(map.LogToHost(map.HostToLog(host)), host);
  EXPECT_NEAR(map.HostToLogSeconds(1'800'000'000.5), 1'134'864'641.0 + 10.0, 1e-6);
}

TEST(ReplayTimeMapTest, SamplesCarryTheMapAcrossALateStretch) {
  // Speed 10: 1 s of host time is 10 s of log, but the replay stalled for 1 s after host 1 s and then sent
  // 2 s of log at once (host 2.0 .. 2.01 s).
  constexpr std::int64_t kS = 1'000'000'000;
  ReplayTimeMap map{.host_t0_ns = 100 * kS, .log_t0_ns = 0, .speed = 10.0};
  map.samples = {{100 * kS, 0}, {101 * kS, 10 * kS}, {102 * kS, 11 * kS}, {102 * kS + 10'000'000, 13 * kS}};
  const auto log_s = [&](double host_s) { return map.HostToLogSeconds(host_s); };
  EXPECT_NEAR(log_s(100.5), 5.0, 1e-6);                // Between samples on time.
  EXPECT_NEAR(log_s(102.005), 12.0, 1e-6);             // Inside the burst.
  EXPECT_NEAR(log_s(102.01 + 0.5), 13.0 + 5.0, 1e-6);  // After the samples: at the speed.
  EXPECT_NEAR(log_s(99.9), -1.0, 1e-6);                // Before them: at the speed.
  std::string error;
  const std::optional<ReplayTimeMap> back = ReplayTimeMap::FromJson(map.ToJson(), &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->samples, map.samples);
  EXPECT_FALSE(ReplayTimeMap::FromJson(
      R"({"host_t0_ns": 1, "log_t0_ns": 2, "speed": 1, "samples": [[5, 5], [4, 6]]})", &error));
  EXPECT_FALSE(
      ReplayTimeMap::FromJson(R"({"host_t0_ns": 1, "log_t0_ns": 2, "speed": 1, "samples": [[5]]})", &error));
}

TEST(ReplayTimeMapTest, JsonRoundTripAndStrictParsing) {
  const ReplayTimeMap map{.host_t0_ns = 17, .log_t0_ns = -3, .speed = 2.5};
  std::string error;
  const std::optional<ReplayTimeMap> back = ReplayTimeMap::FromJson(map.ToJson(), &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->host_t0_ns, 17);
  EXPECT_EQ(back->log_t0_ns, -3);
  EXPECT_EQ(back->speed, 2.5);
  EXPECT_FALSE(ReplayTimeMap::FromJson("not json", &error));
  EXPECT_FALSE(ReplayTimeMap::FromJson(R"({"host_t0_ns": 1, "log_t0_ns": 2})", &error));
  EXPECT_NE(error.find("speed"), std::string::npos);
  EXPECT_FALSE(ReplayTimeMap::FromJson(R"({"host_t0_ns": 1, "log_t0_ns": 2, "speed": 0})", &error));
  EXPECT_FALSE(ReplayTimeMap::FromJson(R"({"host_t0_ns": 1, "log_t0_ns": 2, "speed": 1, "x": 1})", &error));
  EXPECT_NE(error.find("x"), std::string::npos);
  EXPECT_FALSE(ReplayTimeMap::FromJson(R"({"host_t0_ns": "1", "log_t0_ns": 2, "speed": 1})", &error));
}

TEST(ReplayTimeMapTest, WritesAndReadsAFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "wsdf_replay_time_map.json";
  const ReplayTimeMap map{.host_t0_ns = 5, .log_t0_ns = 6, .speed = 1.0};
  std::string error;
  ASSERT_TRUE(map.Write(path, &error)) << error;
  const std::optional<ReplayTimeMap> back = ReplayTimeMap::Read(path, &error);
  ASSERT_TRUE(back) << error;
  EXPECT_EQ(back->log_t0_ns, 6);
  std::filesystem::remove(path);
  EXPECT_FALSE(ReplayTimeMap::Read(path, &error));
  EXPECT_NE(error.find(path.string()), std::string::npos);
}

}  // namespace
}  // namespace wsdf::replay
