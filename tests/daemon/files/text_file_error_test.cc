#include "daemon/files/text_file_error.h"

#include <string>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(TextFileErrorTest, FormatsFileLineAndMessage) {
  const TextFileError error("traj.tum", 12, "expected 8 values");
  EXPECT_EQ(std::string(error.what()), "traj.tum:12: expected 8 values");
  EXPECT_EQ(error.line(), 12u);
}

TEST(TextFileErrorTest, OmitsTheLineWhenZero) {
  EXPECT_EQ(std::string(TextFileError("traj.tum", 0, "cannot open").what()), "traj.tum: cannot open");
}

}  // namespace
}  // namespace wsdf
