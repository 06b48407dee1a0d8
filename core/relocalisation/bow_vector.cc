#include "core/relocalisation/bow_vector.h"

#include <algorithm>
#include <cmath>

namespace wsdf {

BowVector MakeBowVector(std::vector<BowEntry> occurrences) {
  std::sort(occurrences.begin(), occurrences.end(),
            [](const BowEntry& a, const BowEntry& b) { return a.word < b.word; });
  BowVector bow;
  double total = 0.0;
  for (const BowEntry& e : occurrences) {
    if (!(e.weight > 0.0)) continue;
    if (!bow.entries.empty() && bow.entries.back().word == e.word)
      bow.entries.back().weight += e.weight;
    else
      bow.entries.push_back(e);
    total += e.weight;
  }
  if (total > 0.0)
    for (BowEntry& e : bow.entries) e.weight /= total;
  return bow;
}

double L1Score(const BowVector& a, const BowVector& b) {
  // Over the common words only: |x − y| − |x| − |y| (DBoW2's L1Scoring); the rest contributes |x| + |y|
  // to ‖a − b‖₁, which the normalisation accounts for.
  double sum = 0.0;
  auto ia = a.entries.begin(), ib = b.entries.begin();
  while (ia != a.entries.end() && ib != b.entries.end()) {
    if (ia->word < ib->word) {
      ++ia;
    } else if (ib->word < ia->word) {
      ++ib;
    } else {
      sum += std::abs(ia->weight - ib->weight) - std::abs(ia->weight) - std::abs(ib->weight);
      ++ia;
      ++ib;
    }
  }
  return -sum / 2.0;
}

}  // namespace wsdf
