#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

const std::filesystem::path kData = WSDF_TEST_DATA_DIR;

class EvalToolsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() /
        ("eval_tools_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs `command` with stdout and stderr into files; returns the exit status.
  int Run(const std::string& command) {
    const std::string full = command + " >" + (dir_ / "stdout").string() + " 2>" + (dir_ / "stderr").string();
    const int status = std::system(full.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string Read(const std::string& name) {
    std::ifstream in(dir_ / name);
    std::ostringstream contents;
    contents << in.rdbuf();
    return contents.str();
  }
  std::string Path(const std::string& name) { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

const std::string kEval = WSDF_EVAL_BINARY;
const std::string kCarmen2Tum = WSDF_CARMEN2TUM_BINARY;

TEST_F(EvalToolsTest, ScoresMitCsailRawOdometryEndToEnd) {
  ASSERT_EQ(Run(kCarmen2Tum + " " + (kData / "carmen" / "mit-csail.clf").string() +
                " --pose odometry --out " + Path("odom.tum")),
            0)
      << Read("stderr");
  ASSERT_EQ(Run(kEval + " relations --relations " + (kData / "carmen" / "mit-csail.relations").string() +
                " --trajectory " + Path("odom.tum") + " --json " + Path("result.json")),
            0)
      << Read("stderr");
  EXPECT_NE(Read("stdout").find("1172 matched, 0 unmatched"), std::string::npos) << Read("stdout");
  const nlohmann::json json = nlohmann::json::parse(Read("result.json"));
  EXPECT_NEAR(json["estimate"]["all"]["translation_m"]["mean"].get<double>(), 1.681, 0.0005);
  EXPECT_NEAR(json["estimate"]["long"]["translation_m"]["mean"].get<double>(), 15.364, 0.0005);
  EXPECT_EQ(json["estimate"]["long"]["matched"], 126);
}

TEST_F(EvalToolsTest, AteOfAReferenceAgainstItselfIsZero) {
  ASSERT_EQ(Run(kCarmen2Tum + " " + (kData / "carmen-corrected" / "aces-corrected.log.gz").string() +
                " --pose logged --out " + Path("ref.tum")),
            0)
      << Read("stderr");
  ASSERT_EQ(Run(kEval + " ate --reference " + Path("ref.tum") + " --trajectory " + Path("ref.tum") +
                " --json " + Path("ate.json")),
            0)
      << Read("stderr");
  const nlohmann::json json = nlohmann::json::parse(Read("ate.json"));
  EXPECT_EQ(json["matched"], 440);
  EXPECT_NEAR(json["translation_m"]["rmse"].get<double>(), 0.0, 1e-6);
  ASSERT_EQ(Run(kEval + " ate --align first-pose --reference " + Path("ref.tum") + " --trajectory " +
                Path("ref.tum")),
            0)
      << Read("stderr");
  EXPECT_NE(Read("stdout").find("aligned on the first pose"), std::string::npos) << Read("stdout");
}

TEST_F(EvalToolsTest, BadInputGivesNonZeroExitAndAClearMessage) {
  std::ofstream(Path("bad.tum")) << "1 2 3\n";
  EXPECT_EQ(Run(kEval + " ate --reference " + Path("bad.tum") + " --trajectory " + Path("bad.tum")), 1);
  EXPECT_NE(Read("stderr").find("bad.tum:1: expected 8 values"), std::string::npos) << Read("stderr");
  EXPECT_EQ(Run(kCarmen2Tum + " " + Path("missing.clf") + " --pose logged --out " + Path("x.tum")), 1);
  EXPECT_NE(Read("stderr").find("missing.clf: cannot open"), std::string::npos) << Read("stderr");
  EXPECT_NE(Run(kEval + " relations --trajectory " + Path("bad.tum")), 0);  // --relations missing.
  EXPECT_NE(Run(kCarmen2Tum + " " + Path("missing.clf") + " --pose sideways --out x"), 0);
}

TEST_F(EvalToolsTest, FailsWhenNothingCanBeScoredOrWritten) {
  std::ofstream(Path("far.tum")) << "5 0 0 0 0 0 0 1\n6 0 0 0 0 0 0 1\n";
  const std::string relations = (kData / "carmen" / "mit-csail.relations").string();
  EXPECT_EQ(Run(kEval + " relations --relations " + relations + " --trajectory " + Path("far.tum")), 1);
  EXPECT_NE(Read("stderr").find("no relation has estimated poses"), std::string::npos) << Read("stderr");
  EXPECT_EQ(Run(kEval + " ate --reference " + Path("far.tum") + " --trajectory " + Path("far.tum") +
                " --json /nonexistent-dir/ate.json"),
            1);
  EXPECT_NE(Read("stderr").find("/nonexistent-dir/ate.json"), std::string::npos) << Read("stderr");
  EXPECT_EQ(Run(kCarmen2Tum + " " + (kData / "carmen" / "mit-csail.clf").string() +
                " --pose odometry --odometry none --out " + Path("none.tum")),
            1);
  EXPECT_NE(Read("stderr").find("no odometry poses"), std::string::npos) << Read("stderr");
}

}  // namespace
