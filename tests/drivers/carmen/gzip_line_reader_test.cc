#include "drivers/carmen/gzip_line_reader.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

class GzipLineReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = std::filesystem::temp_directory_path() /
            ("gzip_line_reader_test_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  void TearDown() override { std::filesystem::remove(path_); }
  void Write(const std::string& contents) { std::ofstream(path_, std::ios::binary) << contents; }
  std::vector<std::string> ReadAll(GzipLineReader& reader) {
    std::vector<std::string> lines;
    std::string line;
    while (reader.ReadLine(&line) == GzipLineReader::Status::kLine) lines.push_back(line);
    return lines;
  }
  std::filesystem::path path_;
};

TEST_F(GzipLineReaderTest, ReadsPlainLinesIncludingAnUnterminatedLastOne) {
  Write("a\n\nbc\nlast");
  GzipLineReader reader(path_);
  EXPECT_TRUE(reader.is_open());
  EXPECT_FALSE(reader.gzip_compressed());
  EXPECT_EQ(ReadAll(reader), (std::vector<std::string>{"a", "", "bc", "last"}));
  std::string line;
  EXPECT_EQ(reader.ReadLine(&line), GzipLineReader::Status::kEndOfFile);
}

TEST_F(GzipLineReaderTest, ReassemblesLinesLongerThanOneChunk) {
  const std::string long_line(200000, 'x');
  Write(long_line + "\nshort\n");
  GzipLineReader reader(path_);
  EXPECT_EQ(ReadAll(reader), (std::vector<std::string>{long_line, "short"}));
}

TEST_F(GzipLineReaderTest, RejectsLinesOverTheLimit) {
  Write(std::string(100, 'y') + "\n");
  GzipLineReader reader(path_, 50);
  std::string line;
  EXPECT_EQ(reader.ReadLine(&line), GzipLineReader::Status::kError);
  EXPECT_EQ(reader.error(), "line longer than 50 bytes");
}

TEST_F(GzipLineReaderTest, EmptyFileHasNoLines) {
  Write("");
  GzipLineReader reader(path_);
  std::string line;
  EXPECT_EQ(reader.ReadLine(&line), GzipLineReader::Status::kEndOfFile);
}

TEST_F(GzipLineReaderTest, MissingFileIsAnError) {
  GzipLineReader reader(path_.string() + ".missing");
  EXPECT_FALSE(reader.is_open());
  std::string line;
  EXPECT_EQ(reader.ReadLine(&line), GzipLineReader::Status::kError);
  EXPECT_EQ(reader.error(), "cannot open: not a regular file");
}

}  // namespace
}  // namespace wsdf
