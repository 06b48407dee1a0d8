#include "drivers/carmen/carmen_log_error.h"

#include <string>

#include <gtest/gtest.h>

namespace wsdf::carmen {
namespace {

TEST(CarmenLogErrorTest, FormatsFileLineAndMessage) {
  const CarmenLogError error("mit-csail.clf", 17, "FLASER: expected 372 tokens, got 371");
  EXPECT_EQ(std::string(error.what()), "mit-csail.clf:17: FLASER: expected 372 tokens, got 371");
  EXPECT_EQ(error.line(), 17u);
}

TEST(CarmenLogErrorTest, OmitsTheLineWhenZero) {
  const CarmenLogError error("x.log", 0, "cannot open");
  EXPECT_EQ(std::string(error.what()), "x.log: cannot open");
  EXPECT_EQ(error.line(), 0u);
}

}  // namespace
}  // namespace wsdf::carmen
