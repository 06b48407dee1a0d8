#include "daemon/files/overwritten_input.h"

#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

class OverwrittenInputTest : public ::testing::Test {
 protected:
  OverwrittenInputTest() : dir_(std::filesystem::temp_directory_path() / "wsdf_overwritten_input_test") {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "run.yaml") << "front_end: {}\n";
    std::ofstream(dir_ / "log.clf") << "FLASER\n";
  }
  ~OverwrittenInputTest() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(OverwrittenInputTest, FindsTheInputAnOutputNamesByAnyPath) {
  const std::vector<NamedInput> inputs{{"LOG", (dir_ / "log.clf").string()},
                                       {"--config", (dir_ / "run.yaml").string()}};
  std::filesystem::create_directories(dir_ / "sub");
  const NamedInput* clash = OverwrittenInput(dir_ / "sub" / ".." / "run.yaml", inputs);
  ASSERT_NE(clash, nullptr);
  EXPECT_EQ(clash->option, "--config");
  std::filesystem::create_symlink(dir_ / "log.clf", dir_ / "link.clf");
  clash = OverwrittenInput(dir_ / "link.clf", inputs);
  ASSERT_NE(clash, nullptr);
  EXPECT_EQ(clash->option, "LOG");
}

TEST_F(OverwrittenInputTest, NewFilesAndInputsNotGivenAreNoClash) {
  const std::vector<NamedInput> inputs{{"--config", ""}, {"LOG", (dir_ / "log.clf").string()}};
  EXPECT_EQ(OverwrittenInput(dir_ / "new.tum", inputs), nullptr);   // does not exist yet
  EXPECT_EQ(OverwrittenInput(dir_ / "run.yaml", inputs), nullptr);  // exists, but is no input given
  EXPECT_EQ(OverwrittenInput(dir_ / "run.yaml", {}), nullptr);
}

}  // namespace
}  // namespace wsdf
