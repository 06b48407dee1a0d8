#include "daemon/map_writer.h"

#include <png.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

MapImage SmallMap() {
  MapImage map;
  map.width = 4;
  map.height = 3;
  map.resolution_m = 0.05;
  map.origin_m = {-1.0, 2.5};
  map.pixels = {0, 254, 205, 0, 254, 254, 254, 254, 205, 205, 205, 205};
  return map;
}

TEST(MapWriter, PgmHasHeaderAndRawPixels) {
  const std::string pgm = EncodePgm(SmallMap());
  ASSERT_EQ(pgm.rfind("P5\n", 0), 0u);
  EXPECT_NE(pgm.find("\n4 3\n255\n"), std::string::npos);
  EXPECT_EQ(pgm.substr(pgm.size() - 12), std::string("\x00\xfe\xcd\x00\xfe\xfe\xfe\xfe\xcd\xcd\xcd\xcd", 12));
}

TEST(MapWriter, YamlFollowsMapServer) {
  const std::string yaml = EncodeMapServerYaml(SmallMap(), "map.pgm");
  EXPECT_NE(yaml.find("image: map.pgm\n"), std::string::npos);
  EXPECT_NE(yaml.find("resolution: 0.05\n"), std::string::npos);
  EXPECT_NE(yaml.find("origin: [-1, 2.5, 0.0]\n"), std::string::npos);
  EXPECT_NE(yaml.find("mode: trinary\n"), std::string::npos);
}

TEST(MapWriter, PngDecodesToTheSameImage) {
  const MapImage map = SmallMap();
  const RgbImage rgb = DrawTrajectory(map, {});
  const std::string bytes = EncodePng(rgb);
  ASSERT_FALSE(bytes.empty());
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()));
  image.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> decoded(PNG_IMAGE_SIZE(image));
  ASSERT_TRUE(png_image_finish_read(&image, nullptr, decoded.data(), 0, nullptr));
  EXPECT_EQ(image.width, 4u);
  EXPECT_EQ(image.height, 3u);
  EXPECT_EQ(decoded, rgb.rgb);
}

TEST(MapWriter, WritesAllThreeFilesOrFailsCleanly) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "wsdf_map_writer_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::string error;
  const std::vector<Pose2D> trajectory = {Pose2D(-0.95, 2.55, 0), Pose2D(-0.85, 2.6, 0)};
  ASSERT_TRUE(WriteMapFiles(SmallMap(), trajectory, (dir / "m").string(), &error)) << error;
  for (const char* ext : {".pgm", ".yaml", ".png"})
    EXPECT_TRUE(std::filesystem::exists(dir / std::string("m").append(ext)));  // GCC 12 -O3: no "m" + string
  EXPECT_FALSE(WriteMapFiles(SmallMap(), trajectory, (dir / "no" / "m").string(), &error));
  EXPECT_FALSE(error.empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace wsdf
