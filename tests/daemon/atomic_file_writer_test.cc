#include "daemon/atomic_file_writer.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class AtomicFileWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wsdf_atomic_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(AtomicFileWriterTest, WritesAndReplacesWholeFiles) {
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(dir_ / "a.txt", "first", &error)) << error;
  EXPECT_EQ(Slurp(dir_ / "a.txt"), "first");
  ASSERT_TRUE(WriteFileAtomically(dir_ / "a.txt", std::string(100000, 'x'), &error)) << error;
  EXPECT_EQ(Slurp(dir_ / "a.txt").size(), 100000u);
  // No temporary left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1);
}

TEST_F(AtomicFileWriterTest, FailureLeavesTheOldFileAndSaysWhy) {
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(dir_ / "keep.txt", "old", &error));
  EXPECT_FALSE(WriteFileAtomically(dir_ / "missing_dir" / "x.txt", "new", &error));
  EXPECT_NE(error.find("missing_dir"), std::string::npos) << error;
  // Renaming a file over a directory fails: the directory stays and no temporary remains.
  std::filesystem::create_directories(dir_ / "is_a_dir");
  error.clear();
  EXPECT_FALSE(WriteFileAtomically(dir_ / "is_a_dir", "new", &error));
  EXPECT_FALSE(error.empty());
  EXPECT_TRUE(std::filesystem::is_directory(dir_ / "is_a_dir"));
  EXPECT_EQ(Slurp(dir_ / "keep.txt"), "old");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 2);
}

}  // namespace
}  // namespace wsdf
