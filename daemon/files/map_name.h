#pragma once

#include <string_view>

namespace wsdf::daemon {

/// True for a map name that the daemon accepts wherever a map is named (save_map, state.final_map_name,
/// state.load_state, --load-state): 1 to 64 of [A-Za-z0-9_-], so never a path.
bool IsValidMapName(std::string_view name);

}  // namespace wsdf::daemon
