#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/relocalisation/bow_vector.h"

namespace wsdf {

/// One answer of BowDatabase::Query.
struct BowCandidate {
  int map_index = 0;   ///< The submap id bound when it was added.
  double score = 0.0;  ///< L1Score with the query, in [0, 1].
};

/// DBoW2's database: an inverted index word → (entry, weight) over the bag-of-words vectors of the map's
/// submaps, each bound to its map index (the submap id). Query scores only the entries that share a word
/// with the query. Not thread-safe while adding; Query is const.
class BowDatabase {
 public:
  /// Adds a submap's vector; returns its entry id (0, 1, ...).
  std::size_t Add(int map_index, const BowVector& bow);
  /// The `top_k` entries with the highest L1 score (ties: lower entry first); entries sharing no word with
  /// the query are never returned.
  std::vector<BowCandidate> Query(const BowVector& bow, std::size_t top_k) const;

  std::size_t size() const { return map_index_.size(); }
  int map_index(std::size_t entry) const { return map_index_[entry]; }

 private:
  struct Posting {
    std::uint32_t entry;
    double weight;
  };
  std::vector<std::vector<Posting>> inverted_;  // by word
  std::vector<int> map_index_;                  // by entry
};

}  // namespace wsdf
