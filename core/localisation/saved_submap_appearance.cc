#include "core/localisation/saved_submap_appearance.h"

#include <cmath>

namespace wsdf {

SlamStateSubmapDescription ToDescription(const SubmapAppearance& appearance) {
  SlamStateSubmapDescription description;
  description.keypoints_m = appearance.features.keypoints_m;
  description.descriptors = appearance.features.descriptors;
  description.bow.reserve(appearance.bow.entries.size());
  for (const BowEntry& entry : appearance.bow.entries) description.bow.push_back({entry.word, entry.weight});
  return description;
}

std::size_t DescribeSubmaps(const Relocaliser& relocaliser, SlamState* state) {
  const bool same_ids =
      state->vocabulary_id == relocaliser.vocabulary_id() && state->features_id == relocaliser.features_id();
  std::size_t described = 0;
  for (SlamStateSubmap& submap : state->submaps) {
    if (same_ids && !submap.description.empty()) continue;
    submap.description = ToDescription(relocaliser.Describe(*submap.submap));
    ++described;
  }
  state->vocabulary_id = relocaliser.vocabulary_id();
  state->features_id = relocaliser.features_id();
  return described;
}

std::optional<SubmapAppearance> SavedAppearance(const Relocaliser& relocaliser, const SlamState& state,
                                                std::size_t index, std::string* why) {
  const auto fail = [why](std::string reason) -> std::optional<SubmapAppearance> {
    *why = std::move(reason);
    return std::nullopt;
  };
  if (state.vocabulary_id.empty()) return fail("the map was saved without descriptions");
  if (state.vocabulary_id != relocaliser.vocabulary_id())
    return fail("described with vocabulary " + state.vocabulary_id + ", not " + relocaliser.vocabulary_id());
  if (state.features_id != relocaliser.features_id())
    return fail("described with features '" + state.features_id + "', not '" + relocaliser.features_id() +
                "'");
  const SlamStateSubmapDescription& saved = state.submaps[index].description;
  const std::string submap = "submap " + std::to_string(index) + ": ";
  if (saved.empty()) return fail(submap + "not described");
  if (saved.keypoints_m.size() != saved.descriptors.size())
    return fail(submap + "keypoints and descriptors differ in number");
  SubmapAppearance appearance;
  double sum = 0.0;
  for (std::size_t i = 0; i < saved.bow.size(); ++i) {
    const BowWord& word = saved.bow[i];
    if (word.word_id >= relocaliser.vocabulary().num_words() ||
        (i > 0 && word.word_id <= saved.bow[i - 1].word_id) || !std::isfinite(word.weight) ||
        word.weight < 0.0)
      return fail(submap + "a bag-of-words word outside the vocabulary, out of order or with a bad weight");
    sum += word.weight;
    appearance.bow.entries.push_back({word.word_id, word.weight});
  }
  if (!saved.bow.empty() && std::abs(sum - 1.0) > 1e-6)
    return fail(submap + "bag-of-words weights do not sum to 1");
  if (saved.bow.empty() != saved.descriptors.empty())
    return fail(submap + "a bag of words without descriptors or descriptors without one");
  for (const Eigen::Vector2d& keypoint : saved.keypoints_m)
    if (!keypoint.allFinite()) return fail(submap + "a keypoint is not finite");
  appearance.features.keypoints_m = saved.keypoints_m;
  appearance.features.descriptors = saved.descriptors;
  appearance.features.diagnostics.kept_keypoints = saved.descriptors.size();
  return appearance;
}

}  // namespace wsdf
