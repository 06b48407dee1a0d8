#include "daemon/state/slam_state_file.h"

#include <filesystem>
#include <fstream>
#include <ios>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "core/localisation/localiser.h"
#include "daemon/state/slam_state_codec.h"
#include "tests/core/slam/synthetic_slam_state.h"

namespace wsdf {
namespace {

std::filesystem::path TempDir() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("wsdf_state_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string ReadBytes(const std::filesystem::path& path) {
  std::string bytes(static_cast<std::size_t>(std::filesystem::file_size(path)), '\0');
  std::ifstream in(path, std::ios::binary);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

TEST(SlamStateFile, SaveLoadSaveGivesTheSameFile) {
  const std::filesystem::path dir = TempDir();
  const SlamState state = testing::MakeSyntheticSlamState(FrontEndKind::kWsdfLm, 60);
  std::string error;
  ASSERT_TRUE(SaveSlamStateFile(dir / "a.wsdfstate", state, &error)) << error;
  SlamState loaded;
  ASSERT_TRUE(LoadSlamStateFile(dir / "a.wsdfstate", FrontEndOptions{}, &loaded, &error)) << error;
  ASSERT_TRUE(SaveSlamStateFile(dir / "b.wsdfstate", loaded, &error)) << error;
  const std::string a = ReadBytes(dir / "a.wsdfstate");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, ReadBytes(dir / "b.wsdfstate"));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);  // no temporaries left
  std::filesystem::remove_all(dir);
}

TEST(SlamStateFile, BadFilesAreRefusedWithTheirNameAndTheStateIsUntouched) {
  const std::filesystem::path dir = TempDir();
  const SlamState state = testing::MakeSyntheticSlamState(FrontEndKind::kWsdfLm, 60);
  const std::string bytes = EncodeSlamState(state);
  { std::ofstream(dir / "cut.wsdfstate", std::ios::binary) << bytes.substr(0, bytes.size() - 100); }
  SlamState running = state;
  std::string error;
  EXPECT_FALSE(LoadSlamStateFile(dir / "cut.wsdfstate", FrontEndOptions{}, &running, &error));
  EXPECT_EQ(error.rfind((dir / "cut.wsdfstate").string() + ": truncated", 0), 0u) << error;
  EXPECT_EQ(EncodeSlamState(running), bytes);
  EXPECT_FALSE(LoadSlamStateFile(dir / "missing.wsdfstate", FrontEndOptions{}, &running, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
  EXPECT_FALSE(SaveSlamStateFile(dir / "no" / "such" / "dir.wsdfstate", state, &error));
  EXPECT_EQ(EncodeSlamState(running), bytes);
  std::filesystem::remove_all(dir);
}

TEST(SlamStateFile, LocalisingAgainstALoadedMapChangesNeitherTheMapNorTheFile) {
  const std::filesystem::path dir = TempDir();
  std::string error;
  ASSERT_TRUE(SaveSlamStateFile(dir / "map.wsdfstate",
                                testing::MakeSyntheticSlamState(FrontEndKind::kWsdfLm, 60), &error))
      << error;
  const std::string saved = ReadBytes(dir / "map.wsdfstate");
  SlamState map;
  ASSERT_TRUE(LoadSlamStateFile(dir / "map.wsdfstate", FrontEndOptions{}, &map, &error)) << error;
  Localiser localiser(map, LocaliserOptions{});
  localiser.set_pose(Pose2D());
  const auto world = testing::SyntheticWorld::Room();
  for (int i = 0; i < 30; ++i) {
    LaserScan scan = world.Scan(testing::SyntheticLapPose(i), 360);
    scan.stamp = SensorTimeFromSeconds(0.1 * i);
    EXPECT_EQ(localiser.AddScan(scan, std::nullopt).status, LocalisationStatus::kTracking);
  }
  EXPECT_EQ(EncodeSlamState(localiser.map()), saved);
  EXPECT_EQ(EncodeSlamState(map), saved);
  EXPECT_EQ(ReadBytes(dir / "map.wsdfstate"), saved);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wsdf
