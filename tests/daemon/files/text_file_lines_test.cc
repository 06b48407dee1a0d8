#include "daemon/files/text_file_lines.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

// Parses "ok" lines to their length, skips "#" lines, rejects everything else.
std::optional<std::size_t> ParseTestLine(std::string_view line, std::string* error) {
  error->clear();
  if (!line.empty() && line.front() == '#') return std::nullopt;
  if (line.substr(0, 2) == "ok") return line.size();
  *error = "bad line \"" + std::string(line) + "\"";
  return std::nullopt;
}

TEST(TextFileLinesTest, ParsesEveryLineAndSkipsTheOnesTheParserSkips) {
  std::vector<std::size_t> values;
  ParseTextLines("ok\n# note\nokay", "mem", ParseTestLine, [&values](std::size_t v) { values.push_back(v); });
  EXPECT_EQ(values, (std::vector<std::size_t>{2, 4}));
}

TEST(TextFileLinesTest, ThrowsWithSourceAndOneBasedLineNumber) {
  try {
    ParseTextLines("ok\nok\nnope\nok\n", "x.txt", ParseTestLine, [](std::size_t) {});
    FAIL() << "no exception";
  } catch (const TextFileError& e) {
    EXPECT_EQ(std::string(e.what()), "x.txt:3: bad line \"nope\"");
    EXPECT_EQ(e.line(), 3u);
  }
}

TEST(TextFileLinesTest, ReadsAWholeFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "wsdf_text_file_lines_test.txt";
  std::ofstream(path, std::ios::binary) << "a\nb\0c";
  EXPECT_EQ(ReadTextFile(path), std::string("a\nb"));
  std::filesystem::remove(path);
}

TEST(TextFileLinesTest, ReadingADirectoryOrMissingFileThrows) {
  EXPECT_THROW(ReadTextFile(std::filesystem::temp_directory_path()), TextFileError);
  EXPECT_THROW(ReadTextFile("/nonexistent/file.txt"), TextFileError);
}

}  // namespace
}  // namespace wsdf
