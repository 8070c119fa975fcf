// Resources embedded at build time (shaders); see cmake/EmbedResources.cmake.
#pragma once

#include <string_view>

namespace tfs {
/// The content of the embedded file `name` (e.g. "raycast.frag"), or empty when there is none.
std::string_view resource(std::string_view name);
}  // namespace tfs
