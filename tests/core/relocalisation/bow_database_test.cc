#include "core/relocalisation/bow_database.h"

#include <gtest/gtest.h>

#include "core/relocalisation/bow_vector.h"

namespace wsdf {
namespace {

TEST(BowVector, NormalisesAndMergesRepeats) {
  const BowVector v = MakeBowVector({{5, 1.0}, {2, 1.0}, {5, 2.0}, {9, 0.0}});
  ASSERT_EQ(v.entries.size(), 2u);
  EXPECT_EQ(v.entries[0].word, 2u);
  EXPECT_DOUBLE_EQ(v.entries[0].weight, 0.25);
  EXPECT_EQ(v.entries[1].word, 5u);
  EXPECT_DOUBLE_EQ(v.entries[1].weight, 0.75);
}

TEST(BowVector, L1ScoreIsOneForEqualAndZeroForDisjoint) {
  const BowVector a = MakeBowVector({{1, 1.0}, {2, 1.0}});
  const BowVector b = MakeBowVector({{3, 1.0}, {4, 1.0}});
  const BowVector c = MakeBowVector({{1, 1.0}, {3, 1.0}});
  EXPECT_DOUBLE_EQ(L1Score(a, a), 1.0);
  EXPECT_DOUBLE_EQ(L1Score(a, b), 0.0);
  EXPECT_DOUBLE_EQ(L1Score(a, c), 0.5);
}

TEST(BowDatabase, QueryRanksByScoreAndBindsMapIndex) {
  BowDatabase db;
  db.Add(10, MakeBowVector({{1, 1.0}, {2, 1.0}}));
  db.Add(20, MakeBowVector({{3, 1.0}, {4, 1.0}}));
  db.Add(30, MakeBowVector({{1, 1.0}, {3, 1.0}}));
  const std::vector<BowCandidate> result = db.Query(MakeBowVector({{1, 1.0}, {2, 1.0}}), 5);
  ASSERT_EQ(result.size(), 2u) << "entry 20 shares no word";
  EXPECT_EQ(result[0].map_index, 10);
  EXPECT_DOUBLE_EQ(result[0].score, 1.0);
  EXPECT_EQ(result[1].map_index, 30);
  EXPECT_DOUBLE_EQ(result[1].score, 0.5);
  EXPECT_EQ(db.Query(MakeBowVector({{1, 1.0}}), 1).size(), 1u);
  EXPECT_TRUE(db.Query(MakeBowVector({{99, 1.0}}), 3).empty());
}

}  // namespace
}  // namespace wsdf
