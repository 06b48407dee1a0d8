#include "core/relocalisation/bow_database.h"

#include <algorithm>
#include <cmath>

namespace wsdf {

std::size_t BowDatabase::Add(int map_index, const BowVector& bow) {
  const auto entry = static_cast<std::uint32_t>(map_index_.size());
  map_index_.push_back(map_index);
  for (const BowEntry& e : bow.entries) {
    if (e.word >= inverted_.size()) inverted_.resize(e.word + 1u);
    inverted_[e.word].push_back({entry, e.weight});
  }
  return entry;
}

std::vector<BowCandidate> BowDatabase::Query(const BowVector& bow, std::size_t top_k) const {
  // DBoW2's L1 scoring through the inverted file: sum of |q − v| − |q| − |v| over common words.
  std::vector<double> sums(map_index_.size(), 0.0);
  std::vector<bool> touched(map_index_.size(), false);
  for (const BowEntry& q : bow.entries) {
    if (q.word >= inverted_.size()) continue;
    for (const Posting& posting : inverted_[q.word]) {
      sums[posting.entry] +=
          std::abs(q.weight - posting.weight) - std::abs(q.weight) - std::abs(posting.weight);
      touched[posting.entry] = true;
    }
  }
  std::vector<std::size_t> entries;
  for (std::size_t i = 0; i < sums.size(); ++i)
    if (touched[i]) entries.push_back(i);
  const std::size_t n = std::min(top_k, entries.size());
  std::partial_sort(
      entries.begin(), entries.begin() + static_cast<std::ptrdiff_t>(n), entries.end(),
      [&](std::size_t a, std::size_t b) { return sums[a] != sums[b] ? sums[a] < sums[b] : a < b; });
  std::vector<BowCandidate> result;
  for (std::size_t i = 0; i < n; ++i) result.push_back({map_index_[entries[i]], -sums[entries[i]] / 2.0});
  return result;
}

}  // namespace wsdf
