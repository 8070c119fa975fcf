// Resources embedded at build time (shaders); see cmake/EmbedResources.cmake.
#pragma once

#include <span>
#include <string_view>
#include <utility>

namespace tfs {
/// Every embedded file as (name, content): shaders and the built-in presets (names "*.json").
std::span<const std::pair<std::string_view, std::string_view>> resources();
/// The content of the embedded file `name` (e.g. "raycast.frag"), or empty when there is none.
std::string_view resource(std::string_view name);
}  // namespace tfs
