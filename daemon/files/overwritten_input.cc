#include "daemon/files/overwritten_input.h"

#include <system_error>

namespace wsdf {

const NamedInput* OverwrittenInput(const std::filesystem::path& output, std::span<const NamedInput> inputs) {
  for (const NamedInput& input : inputs) {
    std::error_code ec;  // a file that does not exist is no clash
    if (!input.path.empty() && std::filesystem::equivalent(output, input.path, ec)) return &input;
  }
  return nullptr;
}

}  // namespace wsdf
