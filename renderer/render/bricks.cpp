// Brick layout: how many bricks, what slot each takes in which atlas texture.
#include "renderer/render/bricks.h"

#include <algorithm>

#include "renderer/core/error.h"

namespace tfs {

namespace {
int ceilDiv(int a, int b) { return (a + b - 1) / b; }
}  // namespace

std::array<int, 3> BrickLayout::atlasSize(int a) const {
  const int perAtlas = slotsPerAtlas();
  const int count = std::min(perAtlas, brickCount() - a * perAtlas);
  std::array<int, 3> n = slots;
  if (count < perAtlas) {
    // The last atlas: only the layers, rows and slots its bricks fill.
    n[2] = ceilDiv(count, slots[0] * slots[1]);
    n[1] = n[2] > 1 ? slots[1] : ceilDiv(count, slots[0]);
    n[0] = n[2] > 1 || n[1] > 1 ? slots[0] : count;
  }
  return {n[0] * slot[0], n[1] * slot[1], n[2] * slot[2]};
}

void BrickLayout::place(const std::array<int, 3>& b, int& atlas, std::array<int, 3>& origin) const {
  const int i = b[0] + grid[0] * (b[1] + grid[1] * b[2]);
  atlas = i / slotsPerAtlas();
  const int j = i % slotsPerAtlas();
  const std::array<int, 3> s{j % slots[0], (j / slots[0]) % slots[1], j / (slots[0] * slots[1])};
  for (std::size_t a = 0; a < 3; ++a) {
    origin[a] = s[a] * slot[a];
  }
}

std::array<int, 3> BrickLayout::brickVoxels(const std::array<int, 3>& b,
                                            const std::array<int, 3>& dims) const {
  std::array<int, 3> n{};
  for (std::size_t a = 0; a < 3; ++a) {
    n[a] = std::min(brick, dims[a] - 1 - b[a] * brick) + 1;
  }
  return n;
}

std::uint64_t BrickLayout::storedVoxels() const {
  std::uint64_t total = 0;
  for (int a = 0; a < atlases; ++a) {
    const auto n = atlasSize(a);
    total += static_cast<std::uint64_t>(n[0]) * static_cast<std::uint64_t>(n[1]) *
             static_cast<std::uint64_t>(n[2]);
  }
  return total;
}

BrickLayout planBricks(const std::array<int, 3>& dims, int maxTexture, int maxBrick,
                       const TextureFits& fits, const std::string& source) {
  BrickLayout layout;
  const bool small = std::all_of(dims.begin(), dims.end(), [&](int d) { return d <= maxTexture; });
  if (maxBrick <= 0 && small && fits(dims)) {
    layout.slot = dims;
    return layout;
  }
  layout.bricked = true;
  layout.brick = std::clamp(maxBrick > 0 ? maxBrick : BrickLayout::kDefaultBrick, 1,
                            std::max(maxTexture - 1, 1));
  for (std::size_t a = 0; a < 3; ++a) {
    const int cells = dims[a] - 1;
    layout.grid[a] = std::max(1, ceilDiv(cells, layout.brick));
    layout.slot[a] = std::min(layout.brick, std::max(cells, 0)) + 1;
  }
  const int count = layout.brickCount();
  auto& s = layout.slots;
  s[0] = std::min(layout.grid[0], maxTexture / layout.slot[0]);
  s[1] = std::min(ceilDiv(count, s[0]), maxTexture / layout.slot[1]);
  s[2] = std::min(ceilDiv(count, s[0] * s[1]), maxTexture / layout.slot[2]);
  // Shrink the atlas until the GL can allocate it: layers first, then rows, then columns.
  while (!fits({s[0] * layout.slot[0], s[1] * layout.slot[1], s[2] * layout.slot[2]})) {
    int& axis = s[2] > 1 ? s[2] : (s[1] > 1 ? s[1] : s[0]);
    if (axis == 1) {
      throw InputError(source + ": not even one brick of " + std::to_string(layout.slot[0]) + "x" +
                       std::to_string(layout.slot[1]) + "x" + std::to_string(layout.slot[2]) +
                       " voxels fits this GL's textures (try a smaller --max-brick)");
    }
    --axis;
  }
  layout.atlases = ceilDiv(count, layout.slotsPerAtlas());
  if (layout.atlases > BrickLayout::kMaxAtlases) {
    throw InputError(source + ": " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                     std::to_string(dims[2]) + " voxels need " + std::to_string(layout.atlases) +
                     " textures of bricks, more than the " +
                     std::to_string(BrickLayout::kMaxAtlases) +
                     " this renderer samples (crop the volume or use a larger --max-brick)");
  }
  return layout;
}

}  // namespace tfs
