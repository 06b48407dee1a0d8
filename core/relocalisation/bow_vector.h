#pragma once

#include <cstdint>
#include <vector>

namespace wsdf {

/// One word of a bag-of-words vector.
struct BowEntry {
  std::uint32_t word = 0;
  double weight = 0.0;
};

/// A sparse bag-of-words vector (DBoW2's BowVector): entries sorted by word id, weights tf-idf and
/// L1-normalised (they sum to 1). A plain value type.
struct BowVector {
  std::vector<BowEntry> entries;

  bool empty() const { return entries.empty(); }
};

/// Builds a BowVector from one weight per occurrence of a word (any order, repeats summed), L1-normalised.
BowVector MakeBowVector(std::vector<BowEntry> occurrences);

/// DBoW2's L1 score of two L1-normalised vectors: 1 − ½·‖a − b‖₁, in [0, 1] (1 = identical).
double L1Score(const BowVector& a, const BowVector& b);

}  // namespace wsdf
