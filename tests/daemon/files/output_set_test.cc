#include "daemon/files/output_set.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class OutputSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("wsdf_output_set_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Every entry of the directory, dot-files included (what `ls -A` shows).
  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::filesystem::path dir_;
};

TEST_F(OutputSetTest, CommitsEveryOutput) {
  std::string error;
  OutputSet outputs;
  ASSERT_TRUE(outputs.Add(dir_ / "a.txt", &error)) << error;
  ASSERT_TRUE(outputs.Add(dir_ / "b.txt", &error)) << error;
  EXPECT_EQ(outputs.size(), 2u);
  ASSERT_TRUE(outputs.Stage(dir_ / "a.txt", "alpha", &error)) << error;
  {
    std::ofstream b(outputs.StagingPath(dir_ / "b.txt"), std::ios::binary);  // a writer of its own
    b << "beta";
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "a.txt"));  // nothing visible before the commit
  ASSERT_TRUE(outputs.Commit(&error)) << error;
  EXPECT_EQ(Slurp(dir_ / "a.txt"), "alpha");
  EXPECT_EQ(Slurp(dir_ / "b.txt"), "beta");
  EXPECT_EQ(Entries(), (std::vector<std::string>{"a.txt", "b.txt"}));
  EXPECT_EQ(std::filesystem::status(dir_ / "a.txt").permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                std::filesystem::perms::group_read | std::filesystem::perms::others_read);
}

TEST_F(OutputSetTest, ReplacesExistingFilesOnlyOnCommit) {
  std::ofstream(dir_ / "a.txt") << "old";
  std::string error;
  {
    OutputSet outputs;
    ASSERT_TRUE(outputs.Add(dir_ / "a.txt", &error)) << error;
    ASSERT_TRUE(outputs.Stage(dir_ / "a.txt", "new", &error)) << error;
    EXPECT_EQ(Slurp(dir_ / "a.txt"), "old");
  }  // destroyed without Commit(): the old file stays, the temporary goes
  EXPECT_EQ(Slurp(dir_ / "a.txt"), "old");
  EXPECT_EQ(Entries(), std::vector<std::string>{"a.txt"});
  OutputSet outputs;
  ASSERT_TRUE(outputs.Add(dir_ / "a.txt", &error)) << error;
  ASSERT_TRUE(outputs.Stage(dir_ / "a.txt", "new", &error)) << error;
  ASSERT_TRUE(outputs.Commit(&error)) << error;
  EXPECT_EQ(Slurp(dir_ / "a.txt"), "new");
}

TEST_F(OutputSetTest, SecondOutputInAMissingDirectoryFailsBeforeAnyWrite) {
  std::string error;
  OutputSet outputs;
  ASSERT_TRUE(outputs.Add(dir_ / "t.tum", &error)) << error;
  EXPECT_FALSE(outputs.Add(dir_ / "missing_dir" / "m.pgm", &error));
  EXPECT_NE(error.find("cannot create " + (dir_ / "missing_dir" / "m.pgm").string() + ": No such file"),
            std::string::npos)
      << error;
  outputs.Abort();
  EXPECT_TRUE(Entries().empty());
}

TEST_F(OutputSetTest, RejectsADirectoryAndADuplicate) {
  std::filesystem::create_directories(dir_ / "sub");
  std::string error;
  OutputSet outputs;
  EXPECT_FALSE(outputs.Add(dir_ / "sub", &error));
  EXPECT_NE(error.find("is a directory"), std::string::npos) << error;
  ASSERT_TRUE(outputs.Add(dir_ / "a.txt", &error)) << error;
  EXPECT_FALSE(outputs.Add(dir_ / "a.txt", &error));
  EXPECT_NE(error.find("given twice"), std::string::npos) << error;
}

TEST_F(OutputSetTest, FailedRenameRemovesTheOutputsAlreadyCommitted) {
  std::string error;
  OutputSet outputs;
  ASSERT_TRUE(outputs.Add(dir_ / "a.txt", &error)) << error;
  ASSERT_TRUE(outputs.Add(dir_ / "b.txt", &error)) << error;
  ASSERT_TRUE(outputs.Stage(dir_ / "a.txt", "alpha", &error)) << error;
  ASSERT_TRUE(outputs.Stage(dir_ / "b.txt", "beta", &error)) << error;
  // b.txt becomes a non-empty directory after Add(): its rename fails, and a.txt must go again.
  std::filesystem::create_directories(dir_ / "b.txt" / "x");
  EXPECT_FALSE(outputs.Commit(&error));
  EXPECT_NE(error.find("cannot rename the temporary file to " + (dir_ / "b.txt").string()), std::string::npos)
      << error;
  EXPECT_EQ(Entries(), std::vector<std::string>{"b.txt"});  // only the directory made above
}

}  // namespace
}  // namespace wsdf
