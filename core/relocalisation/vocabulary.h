#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/relocalisation/bow_vector.h"
#include "core/relocalisation/orb_descriptor.h"

namespace wsdf {

struct VocabularyOptions {
  /// Branching factor and depth of the tree: at most k^depth words (DBoW2's k and L).
  int branching = 10;
  int depth = 3;
  /// k-majority iterations per node (stops earlier when no assignment changes).
  int max_iterations = 10;
  /// Seed of the k-means++ seeding: the same descriptors and seed give the same vocabulary.
  std::uint64_t seed = 1;

  std::string Validate() const;
};

/// One node of the vocabulary tree, a plain value (the saved state can store the array as is).
struct VocabularyNode {
  OrbDescriptor descriptor{};      ///< Cluster centre (bitwise majority of its descriptors); root: zeros.
  std::uint32_t first_child = 0;   ///< Index of its first child; children are contiguous.
  std::uint32_t num_children = 0;  ///< 0 for a leaf (a word).
  std::uint32_t word = 0;          ///< Word id of a leaf (0 .. num_words − 1).
  float idf = 0.0f;                ///< Leaf: log(N / n_i) over the training maps.
};

/// A DBoW2-style hierarchical vocabulary of ORB descriptors: a tree built by k-majority clustering (binary
/// k-means: Hamming distance, bitwise-majority centres, k-means++ seeding), leaves are words with tf-idf
/// weights. Deterministic training from a seed. Immutable after construction; thread-safe to read.
///
/// Byte layout of Serialize() (little-endian; documented in config/vocabulary/README.md):
///   "WSDFVOC\n" (8 bytes) | u32 version = 1 | u32 branching | u32 depth | u32 num_nodes | u32 num_words |
///   num_nodes × { 32 bytes descriptor | u32 first_child | u32 num_children | u32 word | f32 idf } |
///   u32 CRC-32 (zlib) of every byte before it.
class Vocabulary {
 public:
  /// Trains from the descriptors of each training map (one document per map, for the idf).
  static Vocabulary Train(const std::vector<std::vector<OrbDescriptor>>& maps,
                          const VocabularyOptions& options);
  /// Parses Serialize()'s bytes; on failure returns false and says why in `error` (never crashes).
  static bool Parse(std::string_view bytes, Vocabulary* vocabulary, std::string* error);
  std::string Serialize() const;
  /// Identifies the vocabulary by its shape and the CRC-32 of Serialize()'s bytes
  /// ("wsdfvoc-k10-d3-w1000-crc32-1a2b3c4d"): bag-of-words vectors saved with a map are reused only when the
  /// loaded vocabulary has the same id.
  std::string Id() const;

  /// The leaf a descriptor falls into (greedy descent, nearest child by Hamming distance).
  std::uint32_t WordOf(const OrbDescriptor& descriptor) const;
  /// tf-idf bag of words of a map's descriptors, L1-normalised.
  BowVector Transform(std::span<const OrbDescriptor> descriptors) const;

  std::size_t num_words() const { return num_words_; }
  const std::vector<VocabularyNode>& nodes() const { return nodes_; }
  int branching() const { return branching_; }
  int depth() const { return depth_; }
  bool empty() const { return num_words_ == 0; }

 private:
  void Build(std::span<const OrbDescriptor> descriptors, const std::vector<std::uint32_t>& indices,
             std::uint32_t node, int level, const VocabularyOptions& options, std::uint64_t* rng_state);

  std::vector<VocabularyNode> nodes_;
  std::size_t num_words_ = 0;
  int branching_ = 0;
  int depth_ = 0;
};

}  // namespace wsdf
