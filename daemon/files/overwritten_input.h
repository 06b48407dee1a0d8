#pragma once

#include <filesystem>
#include <span>
#include <string>

namespace wsdf {

/// An input file of a program, with the option that named it (e.g. {"--config", "run.yaml"}).
struct NamedInput {
  std::string option;
  std::string path;  ///< Empty: not given.
};

/// The first of `inputs` that writing `output` would replace: the same file, by std::filesystem::equivalent,
/// so relative paths and links count. nullptr when there is none (or when either does not exist yet).
const NamedInput* OverwrittenInput(const std::filesystem::path& output, std::span<const NamedInput> inputs);

}  // namespace wsdf
