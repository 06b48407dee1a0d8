#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "core/relocalisation/relocaliser.h"
#include "core/slam/slam_state.h"

namespace wsdf {

/// The descriptions a saved map keeps of its submaps for relocalisation by appearance (features and bag of
/// words), made and read with a Relocaliser's vocabulary and feature options, so that loading a map does not
/// render and describe every submap again. Pure computation.

/// Describes every submap of `state` whose description was not made with the relocaliser's vocabulary and
/// feature options (all of them when the state's ids differ from the relocaliser's, none when they match
/// and every submap is described), and sets the state's ids. Returns the number of submaps described.
std::size_t DescribeSubmaps(const Relocaliser& relocaliser, SlamState* state);

/// The appearance saved with submap `index`, when the state's ids are the relocaliser's and the description
/// is consistent with its vocabulary (one descriptor per keypoint, word ids in the vocabulary, increasing,
/// weights ≥ 0 summing to 1). Otherwise nullopt, and `why` says which (a saved map from another vocabulary
/// or extractor, or a description that does not fit) — the caller then describes the submap afresh.
std::optional<SubmapAppearance> SavedAppearance(const Relocaliser& relocaliser, const SlamState& state,
                                                std::size_t index, std::string* why);

/// The state's description of an appearance (a plain copy).
SlamStateSubmapDescription ToDescription(const SubmapAppearance& appearance);

}  // namespace wsdf
