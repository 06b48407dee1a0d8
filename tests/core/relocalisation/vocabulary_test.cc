#include "core/relocalisation/vocabulary.h"

#include <cstdint>
#include <string>

#include <gtest/gtest.h>
#include <zlib.h>

#include "tests/core/relocalisation/relocalisation_test_world.h"

namespace wsdf {
namespace {

std::vector<std::vector<OrbDescriptor>> TrainingMaps() {
  std::vector<std::vector<OrbDescriptor>> maps;
  for (unsigned m = 0; m < 6; ++m) maps.push_back(testing::ClusteredDescriptors(20, 15, 12, 100 + m));
  return maps;
}

Vocabulary SmallVocabulary(std::uint64_t seed) {
  VocabularyOptions options;
  options.branching = 6;
  options.depth = 3;
  options.seed = seed;
  return Vocabulary::Train(TrainingMaps(), options);
}

TEST(Vocabulary, TrainingIsDeterministic) {
  const std::string a = SmallVocabulary(7).Serialize();
  const std::string b = SmallVocabulary(7).Serialize();
  EXPECT_EQ(a, b);
  EXPECT_NE(a, SmallVocabulary(8).Serialize()) << "the seed drives the seeding";
}

TEST(Vocabulary, TreeShapeAndWeights) {
  const Vocabulary vocabulary = SmallVocabulary(1);
  EXPECT_GT(vocabulary.num_words(), 50u);
  EXPECT_LE(vocabulary.num_words(), 216u);  // k^depth
  const BowVector bow = vocabulary.Transform(TrainingMaps()[0]);
  double sum = 0.0;
  for (const BowEntry& e : bow.entries) sum += e.weight;
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_NEAR(L1Score(bow, bow), 1.0, 1e-9);
}

TEST(Vocabulary, SimilarDescriptorsShareWords) {
  const Vocabulary vocabulary = SmallVocabulary(1);
  const auto maps = TrainingMaps();
  // Descriptors of the same cluster (12 flips from one centre) mostly fall into the same word.
  int same = 0;
  for (int i = 0; i + 1 < 15; ++i)
    same += vocabulary.WordOf(maps[0][static_cast<std::size_t>(i)]) ==
            vocabulary.WordOf(maps[0][static_cast<std::size_t>(i + 1)]);
  EXPECT_GE(same, 10);
}

TEST(Vocabulary, RoundTripsThroughBytes) {
  const Vocabulary vocabulary = SmallVocabulary(3);
  const std::string bytes = vocabulary.Serialize();
  Vocabulary parsed;
  std::string error;
  ASSERT_TRUE(Vocabulary::Parse(bytes, &parsed, &error)) << error;
  EXPECT_EQ(parsed.Serialize(), bytes);
  EXPECT_EQ(parsed.num_words(), vocabulary.num_words());
  const auto maps = TrainingMaps();  // a named copy: ranging over TrainingMaps()[2] read a dead temporary
  for (const OrbDescriptor& d : maps[2]) EXPECT_EQ(parsed.WordOf(d), vocabulary.WordOf(d));
}

TEST(Vocabulary, RefusesCorruptBytes) {
  const std::string bytes = SmallVocabulary(3).Serialize();
  Vocabulary parsed;
  std::string error;
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x10);
  EXPECT_FALSE(Vocabulary::Parse(flipped, &parsed, &error));
  EXPECT_NE(error.find("checksum"), std::string::npos) << error;
  EXPECT_FALSE(Vocabulary::Parse(bytes.substr(0, bytes.size() - 1), &parsed, &error));
  EXPECT_NE(error.find("size"), std::string::npos) << error;
  EXPECT_FALSE(Vocabulary::Parse("WSDFVOC\n", &parsed, &error));
  EXPECT_FALSE(Vocabulary::Parse("", &parsed, &error));
  std::string magic = bytes;
  magic[0] = 'X';
  EXPECT_FALSE(Vocabulary::Parse(magic, &parsed, &error));
  EXPECT_NE(error.find("magic"), std::string::npos) << error;
  std::string version = bytes;
  version[8] = 2;
  EXPECT_FALSE(Vocabulary::Parse(version, &parsed, &error));
  EXPECT_NE(error.find("version"), std::string::npos) << error;
  EXPECT_TRUE(parsed.empty()) << "a refused file leaves the output untouched";
}

// Writes a valid CRC-32 over everything but the last four bytes, so that the checks behind it are reached.
void PatchCrc(std::string* bytes) {
  const std::size_t body = bytes->size() - 4;
  const auto crc = static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(bytes->data()), static_cast<uInt>(body)));
  for (std::size_t i = 0; i < 4; ++i) (*bytes)[body + i] = static_cast<char>((crc >> (8 * i)) & 0xffu);
}

TEST(Vocabulary, RefusesNodesOutsideTheTree) {
  // Found by vocabulary_fuzzer: a root without children beside leaves that no node points to parsed, and
  // WordOf() then returned the root's unchecked word (out of range). Every node must be reachable.
  std::string bytes = SmallVocabulary(3).Serialize();
  constexpr std::size_t kHeaderBytes = 28, kRootChildren = kHeaderBytes + 36;
  for (std::size_t i = 0; i < 4; ++i) bytes[kRootChildren + i] = 0;  // root.num_children = 0
  PatchCrc(&bytes);
  Vocabulary parsed;
  std::string error;
  EXPECT_FALSE(Vocabulary::Parse(bytes, &parsed, &error));
  EXPECT_NE(error.find("not in the tree"), std::string::npos) << error;
  EXPECT_TRUE(parsed.empty());
}

TEST(Vocabulary, RefusesANodeWithMoreChildrenThanTheFileHasNodes) {
  // Found by vocabulary_fuzzer in CI: one node (the root) claiming ten children starting at node 1.
  // num_nodes - num_children wrapped around in 32 bits, the bound passed, and the parent count wrote past
  // its end.
  std::string bytes(
      "\x57\x53\x44\x46\x56\x4f\x43\x0a\x01\x00\x00\x00\x0a\x00\x00\x00\x03\x00\x00\x00\x01\x00\x00\x00"
      "\x00\x00\x00\x00\x57\x53\x01\x00\x0a\x00\x00\x00\xa1\x8b\x0c\x34\xde\x77\x77\x77\x77\x77\x77\x77"
      "\x77\x77\x77\x77\xe7\x53\x44\x46\x56\x4f\x43\x0a\x01\x00\x00\x00\x0a\x00\x00\x00\x03\x00\x00\x00"
      "\x00\x00\x00\x00\x2d\x00\xad\x80",
      80);
  PatchCrc(&bytes);
  Vocabulary parsed;
  std::string error;
  EXPECT_FALSE(Vocabulary::Parse(bytes, &parsed, &error));
  EXPECT_NE(error.find("invalid children"), std::string::npos) << error;
  EXPECT_TRUE(parsed.empty());
}

TEST(Vocabulary, EmptyTrainingGivesAnEmptyVocabulary) {
  const Vocabulary vocabulary = Vocabulary::Train({}, VocabularyOptions{});
  EXPECT_TRUE(vocabulary.empty());
  EXPECT_TRUE(vocabulary.Transform(testing::ClusteredDescriptors(1, 3, 0, 1)).empty());
  Vocabulary parsed;
  std::string error;
  EXPECT_TRUE(Vocabulary::Parse(vocabulary.Serialize(), &parsed, &error)) << error;
}

}  // namespace
}  // namespace wsdf
