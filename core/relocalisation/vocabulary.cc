#include "core/relocalisation/vocabulary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include <zlib.h>

namespace wsdf {
namespace {

constexpr char kMagic[8] = {'W', 'S', 'D', 'F', 'V', 'O', 'C', '\n'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 8 + 5 * 4;
constexpr std::size_t kNodeBytes = 32 + 3 * 4 + 4;
constexpr std::uint32_t kMaxNodes = 10'000'000;

// splitmix64: a portable, seedable generator (std:: distributions differ between standard libraries).
std::uint64_t NextRandom(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

OrbDescriptor Majority(std::span<const OrbDescriptor> descriptors,
                       const std::vector<std::uint32_t>& members) {
  std::array<std::uint32_t, 256> ones{};
  for (const std::uint32_t m : members) {
    const OrbDescriptor& d = descriptors[m];
    for (std::size_t bit = 0; bit < 256; ++bit) {
      const unsigned byte = d[bit / 8];  // unsigned before the shift: no int promotion (-Wsign-conversion)
      ones[bit] += (byte >> (bit % 8)) & 1u;
    }
  }
  OrbDescriptor centre{};
  for (std::size_t bit = 0; bit < 256; ++bit)
    if (2 * ones[bit] > members.size())
      centre[bit / 8] = static_cast<std::uint8_t>(centre[bit / 8] | (1u << (bit % 8)));
  return centre;
}

// k-means++ seeding on Hamming distance squared.
std::vector<OrbDescriptor> SeedCentres(std::span<const OrbDescriptor> descriptors,
                                       const std::vector<std::uint32_t>& indices, std::size_t k,
                                       std::uint64_t* rng_state) {
  std::vector<OrbDescriptor> centres;
  centres.push_back(descriptors[indices[NextRandom(rng_state) % indices.size()]]);
  std::vector<double> d2(indices.size(), std::numeric_limits<double>::infinity());
  while (centres.size() < k) {
    double total = 0.0;
    for (std::size_t i = 0; i < indices.size(); ++i) {
      const double d = HammingDistance(descriptors[indices[i]], centres.back());
      d2[i] = std::min(d2[i], d * d);
      total += d2[i];
    }
    if (!(total > 0.0)) break;  // every descriptor equals a centre
    const double target =
        static_cast<double>(NextRandom(rng_state) >> 11) * 0x1.0p-53 * total;  // uniform in [0, total)
    double running = 0.0;
    std::size_t chosen = indices.size() - 1;
    for (std::size_t i = 0; i < indices.size(); ++i) {
      running += d2[i];
      if (running > target && d2[i] > 0.0) {
        chosen = i;
        break;
      }
    }
    centres.push_back(descriptors[indices[chosen]]);
  }
  return centres;
}

std::size_t Nearest(const OrbDescriptor& d, const std::vector<OrbDescriptor>& centres) {
  std::size_t best = 0;
  int best_distance = std::numeric_limits<int>::max();
  for (std::size_t c = 0; c < centres.size(); ++c) {
    const int distance = HammingDistance(d, centres[c]);
    if (distance < best_distance) {
      best_distance = distance;
      best = c;
    }
  }
  return best;
}

void PutU32(std::uint32_t value, std::string* out) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<char>((value >> (8 * i)) & 0xffu));
}
std::uint32_t GetU32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint32_t Crc32(const unsigned char* data, std::size_t size) {
  return static_cast<std::uint32_t>(crc32(0L, data, static_cast<uInt>(size)));
}

bool Fail(std::string* error, std::string message) {
  *error = std::move(message);
  return false;
}

}  // namespace

std::string VocabularyOptions::Validate() const {
  if (branching < 2 || branching > 64) return "branching must be in [2, 64]";
  if (depth < 1 || depth > 8) return "depth must be in [1, 8]";
  if (std::pow(static_cast<double>(branching), depth) > 1e7) return "branching^depth must be <= 1e7";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  return {};
}

Vocabulary Vocabulary::Train(const std::vector<std::vector<OrbDescriptor>>& maps,
                             const VocabularyOptions& options) {
  Vocabulary vocabulary;
  vocabulary.branching_ = options.branching;
  vocabulary.depth_ = options.depth;
  std::vector<OrbDescriptor> all;
  for (const auto& map : maps) all.insert(all.end(), map.begin(), map.end());
  vocabulary.nodes_.emplace_back();  // root
  std::vector<std::uint32_t> indices(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
  std::uint64_t rng_state = options.seed;
  if (!all.empty()) vocabulary.Build(all, indices, 0, 0, options, &rng_state);
  // Words: the leaves, in node order (the root alone is no word).
  for (VocabularyNode& node : vocabulary.nodes_)
    if (node.num_children == 0 && &node != &vocabulary.nodes_.front())
      node.word = static_cast<std::uint32_t>(vocabulary.num_words_++);
  // idf over the training maps.
  std::vector<std::uint32_t> maps_with_word(vocabulary.num_words_, 0);
  std::vector<std::uint32_t> last_map(vocabulary.num_words_, std::numeric_limits<std::uint32_t>::max());
  for (std::size_t m = 0; m < maps.size(); ++m) {
    for (const OrbDescriptor& d : maps[m]) {
      const std::uint32_t word = vocabulary.WordOf(d);
      if (last_map[word] != m) {
        last_map[word] = static_cast<std::uint32_t>(m);
        ++maps_with_word[word];
      }
    }
  }
  const double n = static_cast<double>(maps.size());
  for (VocabularyNode& node : vocabulary.nodes_) {
    if (node.num_children != 0 || vocabulary.num_words_ == 0 || &node == &vocabulary.nodes_.front()) continue;
    const std::uint32_t count = maps_with_word[node.word];
    node.idf = count == 0 ? 0.0f : static_cast<float>(std::log(n / count));
  }
  return vocabulary;
}

void Vocabulary::Build(std::span<const OrbDescriptor> descriptors, const std::vector<std::uint32_t>& indices,
                       std::uint32_t node, int level, const VocabularyOptions& options,
                       std::uint64_t* rng_state) {
  const auto k = static_cast<std::size_t>(options.branching);
  std::vector<std::vector<std::uint32_t>> clusters;
  std::vector<OrbDescriptor> centres;
  if (indices.size() <= k) {
    for (const std::uint32_t i : indices) {
      clusters.push_back({i});
      centres.push_back(descriptors[i]);
    }
  } else {
    centres = SeedCentres(descriptors, indices, k, rng_state);
    std::vector<std::size_t> assignment(indices.size(), centres.size());
    for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
      bool changed = false;
      for (std::size_t i = 0; i < indices.size(); ++i) {
        const std::size_t c = Nearest(descriptors[indices[i]], centres);
        changed = changed || c != assignment[i];
        assignment[i] = c;
      }
      clusters.assign(centres.size(), {});
      for (std::size_t i = 0; i < indices.size(); ++i) clusters[assignment[i]].push_back(indices[i]);
      if (!changed) break;
      for (std::size_t c = 0; c < centres.size(); ++c)
        if (!clusters[c].empty()) centres[c] = Majority(descriptors, clusters[c]);
    }
    // Drop empty clusters (k-means may leave some).
    std::vector<std::vector<std::uint32_t>> kept_clusters;
    std::vector<OrbDescriptor> kept_centres;
    for (std::size_t c = 0; c < centres.size(); ++c) {
      if (clusters[c].empty()) continue;
      kept_clusters.push_back(std::move(clusters[c]));
      kept_centres.push_back(centres[c]);
    }
    clusters = std::move(kept_clusters);
    centres = std::move(kept_centres);
  }
  const auto first_child = static_cast<std::uint32_t>(nodes_.size());
  nodes_[node].first_child = first_child;
  nodes_[node].num_children = static_cast<std::uint32_t>(centres.size());
  for (const OrbDescriptor& centre : centres) {
    VocabularyNode child;
    child.descriptor = centre;
    nodes_.push_back(child);
  }
  if (level + 1 >= options.depth) return;
  for (std::size_t c = 0; c < clusters.size(); ++c)
    if (clusters[c].size() > 1)
      Build(descriptors, clusters[c], first_child + static_cast<std::uint32_t>(c), level + 1, options,
            rng_state);
}

std::uint32_t Vocabulary::WordOf(const OrbDescriptor& descriptor) const {
  std::uint32_t node = 0;
  while (nodes_[node].num_children != 0) {
    const VocabularyNode& parent = nodes_[node];
    std::uint32_t best = parent.first_child;
    int best_distance = std::numeric_limits<int>::max();
    for (std::uint32_t c = parent.first_child; c < parent.first_child + parent.num_children; ++c) {
      const int distance = HammingDistance(descriptor, nodes_[c].descriptor);
      if (distance < best_distance) {
        best_distance = distance;
        best = c;
      }
    }
    node = best;
  }
  return nodes_[node].word;
}

BowVector Vocabulary::Transform(std::span<const OrbDescriptor> descriptors) const {
  if (empty()) return {};
  std::vector<BowEntry> occurrences;
  occurrences.reserve(descriptors.size());
  for (const OrbDescriptor& d : descriptors) {
    const std::uint32_t word = WordOf(d);
    occurrences.push_back({word, 0.0});
  }
  // idf per word: the leaves in node order carry words 0..n−1.
  std::vector<double> idf(num_words_, 0.0);
  for (const VocabularyNode& node : nodes_)
    if (node.num_children == 0 && &node != &nodes_.front()) idf[node.word] = node.idf;
  for (BowEntry& e : occurrences) e.weight = idf[e.word];
  return MakeBowVector(std::move(occurrences));
}

std::string Vocabulary::Serialize() const {
  std::string out(kMagic, sizeof(kMagic));
  PutU32(kVersion, &out);
  PutU32(static_cast<std::uint32_t>(branching_), &out);
  PutU32(static_cast<std::uint32_t>(depth_), &out);
  PutU32(static_cast<std::uint32_t>(nodes_.size()), &out);
  PutU32(static_cast<std::uint32_t>(num_words_), &out);
  for (const VocabularyNode& node : nodes_) {
    out.append(reinterpret_cast<const char*>(node.descriptor.data()), node.descriptor.size());
    PutU32(node.first_child, &out);
    PutU32(node.num_children, &out);
    PutU32(node.word, &out);
    std::uint32_t idf_bits = 0;
    std::memcpy(&idf_bits, &node.idf, 4);
    PutU32(idf_bits, &out);
  }
  PutU32(Crc32(reinterpret_cast<const unsigned char*>(out.data()), out.size()), &out);
  return out;
}

std::string Vocabulary::Id() const {
  const std::string bytes = Serialize();
  const auto* tail = reinterpret_cast<const unsigned char*>(bytes.data() + bytes.size() - 4);
  char text[96];
  std::snprintf(text, sizeof(text), "wsdfvoc-k%d-d%d-w%zu-crc32-%08x", branching_, depth_, num_words_,
                static_cast<unsigned>(GetU32(tail)));
  return text;
}

bool Vocabulary::Parse(std::string_view bytes, Vocabulary* vocabulary, std::string* error) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < kHeaderBytes + 4 || std::memcmp(p, kMagic, sizeof(kMagic)) != 0)
    return Fail(error, "not a wsdf vocabulary (bad magic or too short)");
  const std::uint32_t version = GetU32(p + 8);
  if (version != kVersion)
    return Fail(error, std::string("unsupported vocabulary version ").append(std::to_string(version)));
  const std::uint32_t branching = GetU32(p + 12), depth = GetU32(p + 16), num_nodes = GetU32(p + 20),
                      num_words = GetU32(p + 24);
  if (branching < 2 || branching > 64 || depth < 1 || depth > 8 || num_nodes < 1 || num_nodes > kMaxNodes ||
      num_words >= num_nodes)
    return Fail(error, "vocabulary header out of range");
  const std::size_t expected = kHeaderBytes + static_cast<std::size_t>(num_nodes) * kNodeBytes + 4;
  if (bytes.size() != expected)
    return Fail(error, std::string("vocabulary size ")
                           .append(std::to_string(bytes.size()))
                           .append(" bytes, expected ")
                           .append(std::to_string(expected)));
  if (Crc32(p, expected - 4) != GetU32(p + expected - 4)) return Fail(error, "vocabulary checksum mismatch");
  Vocabulary parsed;
  parsed.branching_ = static_cast<int>(branching);
  parsed.depth_ = static_cast<int>(depth);
  parsed.nodes_.resize(num_nodes);
  std::vector<bool> word_seen(num_words, false);
  std::size_t leaves = 0;
  for (std::uint32_t n = 0; n < num_nodes; ++n) {
    const unsigned char* q = p + kHeaderBytes + static_cast<std::size_t>(n) * kNodeBytes;
    VocabularyNode& node = parsed.nodes_[n];
    std::memcpy(node.descriptor.data(), q, 32);
    node.first_child = GetU32(q + 32);
    node.num_children = GetU32(q + 36);
    node.word = GetU32(q + 40);
    const std::uint32_t idf_bits = GetU32(q + 44);
    std::memcpy(&node.idf, &idf_bits, 4);
    // In 64 bits: num_nodes - num_children would wrap for a node with more children than the file has
    // nodes (found by vocabulary_fuzzer), and first_child + num_children could wrap too.
    const std::uint64_t children_end =
        static_cast<std::uint64_t>(node.first_child) + static_cast<std::uint64_t>(node.num_children);
    if (node.num_children > branching ||
        (node.num_children > 0 && (node.first_child <= n || children_end > num_nodes)))
      return Fail(error,
                  std::string("vocabulary node ").append(std::to_string(n)).append(" has invalid children"));
    if (node.num_children == 0 && n != 0) {
      if (node.word >= num_words || word_seen[node.word] || !std::isfinite(node.idf) || node.idf < 0.0f)
        return Fail(error, std::string("vocabulary leaf ")
                               .append(std::to_string(n))
                               .append(" has an invalid word or weight"));
      word_seen[node.word] = true;
      ++leaves;
    }
  }
  if (leaves != num_words) return Fail(error, "vocabulary word count does not match its leaves");
  // Children after their parent bounds the descent. Every non-root node must have exactly one parent: then
  // following parents strictly lowers the index down to the root, so every node is reachable from it (a
  // tree), and a descent from the root ends at a checked leaf, never at an unchecked node (e.g. a root
  // without children beside orphaned leaves).
  std::vector<std::uint8_t> parents(num_nodes, 0);
  for (const VocabularyNode& node : parsed.nodes_)
    for (std::uint32_t c = node.first_child; c < node.first_child + node.num_children; ++c)
      if (++parents[c] > 1)
        return Fail(error,
                    std::string("vocabulary node ").append(std::to_string(c)).append(" has two parents"));
  for (std::uint32_t n = 1; n < num_nodes; ++n)
    if (parents[n] == 0)
      return Fail(error,
                  std::string("vocabulary node ").append(std::to_string(n)).append(" is not in the tree"));
  parsed.num_words_ = num_words;
  *vocabulary = std::move(parsed);
  return true;
}

}  // namespace wsdf
