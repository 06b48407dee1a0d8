#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "core/relocalisation/vocabulary.h"

namespace wsdf {

/// Reads and parses a relocalisation vocabulary file (config/vocabulary/). nullptr with `*error` on failure:
/// the file that could not be read, or the file and what is wrong with its contents.
std::shared_ptr<const Vocabulary> LoadVocabularyFile(const std::filesystem::path& file, std::string* error);

}  // namespace wsdf
