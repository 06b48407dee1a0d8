#include "drivers/carmen/text_tokens.h"

#include <cmath>

#include <gtest/gtest.h>

namespace wsdf {
namespace {

TEST(TextTokensTest, SplitsOnAnyWhitespace) {
  EXPECT_EQ(SplitTokens(" a\tbb  c\r\n"), (std::vector<std::string_view>{"a", "bb", "c"}));
  EXPECT_TRUE(SplitTokens("").empty());
  EXPECT_TRUE(SplitTokens(" \t ").empty());
}

TEST(TextTokensTest, ParsesNumbers) {
  EXPECT_EQ(ParseDouble("1.5"), 1.5);
  EXPECT_EQ(ParseDouble("-2e-3"), -2e-3);
  EXPECT_EQ(ParseDouble("+7"), 7.0);
  EXPECT_EQ(ParseDouble("81.91"), 81.91);
  EXPECT_TRUE(std::isnan(ParseDouble("nan").value_or(0.0)));
  EXPECT_TRUE(std::isinf(ParseDouble("-inf").value_or(0.0)));
}

TEST(TextTokensTest, RejectsNonNumbers) {
  EXPECT_FALSE(ParseDouble(""));
  EXPECT_FALSE(ParseDouble("+"));
  EXPECT_FALSE(ParseDouble("1.0x"));
  EXPECT_FALSE(ParseDouble("+-1"));
  EXPECT_FALSE(ParseDouble("++1"));
  EXPECT_FALSE(ParseDouble(" 1"));
  EXPECT_FALSE(ParseDouble("1e999"));
  EXPECT_FALSE(ParseDouble("pippo"));
}

TEST(TextTokensTest, ParsesIntegers) {
  EXPECT_EQ(ParseInteger("361"), 361);
  EXPECT_EQ(ParseInteger("-4"), -4);
  EXPECT_FALSE(ParseInteger("3.0"));
  EXPECT_FALSE(ParseInteger("99999999999999999999"));
  EXPECT_FALSE(ParseInteger(""));
}

}  // namespace
}  // namespace wsdf
