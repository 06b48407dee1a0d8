#include "daemon/files/relations_file.h"

#include <string>

#include <gtest/gtest.h>

#include "daemon/files/text_file_error.h"

namespace wsdf {
namespace {

const std::filesystem::path kData = WSDF_TEST_DATA_DIR;

TEST(RelationsFileTest, ParsesAFreiburgLine) {
  std::string error;
  const std::optional<Relation> relation = ParseRelationLine(
      "1134864645.90321 1134864646.32420 0.31293 0.02935 0.00000  0.00000 0.00000 0.24198", &error);
  ASSERT_TRUE(relation.has_value()) << error;
  EXPECT_DOUBLE_EQ(relation->t1_s, 1134864645.90321);
  EXPECT_DOUBLE_EQ(relation->t2_s, 1134864646.32420);
  EXPECT_DOUBLE_EQ(relation->T_1_2.x(), 0.31293);
  EXPECT_DOUBLE_EQ(relation->T_1_2.y(), 0.02935);
  EXPECT_DOUBLE_EQ(relation->T_1_2.yaw(), 0.24198);
}

TEST(RelationsFileTest, AllowsCommentsAndReversedStamps) {
  const std::vector<Relation> relations = ParseRelations("# t1 t2 x y z r p y\n\n5 3 1 0 0 0 0 0\n", "mem");
  ASSERT_EQ(relations.size(), 1u);
  EXPECT_DOUBLE_EQ(relations[0].t1_s, 5.0);
  EXPECT_DOUBLE_EQ(relations[0].t2_s, 3.0);
}

TEST(RelationsFileTest, RejectsMalformedLines) {
  std::string error;
  EXPECT_FALSE(ParseRelationLine("1 2 3 4 5 6 7", &error));
  EXPECT_EQ(error, "expected 8 values (t1 t2 x y z roll pitch yaw), got 7");
  EXPECT_FALSE(ParseRelationLine("1 2 3 4 5 6 7 yaw", &error));
  EXPECT_EQ(error, "yaw \"yaw\" is not a finite number");
  EXPECT_FALSE(ParseRelationLine("1 inf 3 4 5 6 7 8", &error));
  EXPECT_EQ(error, "t2 \"inf\" is not a finite number");
}

TEST(RelationsFileTest, ReportsFileAndLine) {
  try {
    ParseRelations("1 2 0 0 0 0 0 0\n1 2 0 0 0 0 0\n", "x.relations");
    FAIL() << "no exception";
  } catch (const TextFileError& e) {
    EXPECT_EQ(std::string(e.what()), "x.relations:2: expected 8 values (t1 t2 x y z roll pitch yaw), got 7");
  }
}

TEST(RelationsFileTest, ReadsTheMitCsailRelations) {
  const std::vector<Relation> relations = ReadRelations(kData / "carmen" / "mit-csail.relations");
  ASSERT_EQ(relations.size(), 1172u);
  EXPECT_DOUBLE_EQ(relations[2].t1_s, 1134864648.46323);
  EXPECT_DOUBLE_EQ(relations[2].T_1_2.yaw(), 0.07966);
}

TEST(RelationsFileTest, MissingFileIsAnError) {
  try {
    ReadRelations("/nonexistent/x.relations");
    FAIL() << "no exception";
  } catch (const TextFileError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/x.relations: cannot open: not a regular file");
    EXPECT_EQ(e.line(), 0u);
  }
}

}  // namespace
}  // namespace wsdf
