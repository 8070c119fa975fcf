// The ray caster's uniforms of one frame, laid out as the shader's std140 block `Frame`
// (resources/shaders/raycast/interface.glsl): each 3-vector shares its 16 bytes with the scalar
// after it. One buffer update per render writes it; ShaderVariants.TheFrameBlockMatchesItsMirror
// checks every offset against the driver's.
#pragma once

#include <array>
#include <cstddef>

namespace tfs {

struct alignas(16) FrameUniforms {
  std::array<float, 3> extent{};
  float halfHeight = 0.0f;
  std::array<float, 3> clipLo{};
  float aspect = 0.0f;
  std::array<float, 3> clipHi{};
  float dt = 0.0f;
  std::array<float, 3> eye{};
  float ertThreshold = 0.0f;
  std::array<float, 3> right{};
  float labelRatio = 1.0f;
  std::array<float, 3> up{};
  float labelIdScale = 255.0f;
  std::array<float, 3> forward{};
  float labelRowScale = 1.0f;
  std::array<float, 4> viewport{};
  std::array<float, 3> tableMap{};
  float pad3 = 0.0f;
  std::array<float, 3> background{};
  float pad4 = 0.0f;
  std::array<float, 4> phong{};
  std::array<float, 3> voxel{};
  float pad5 = 0.0f;
  std::array<float, 3> gradScale{};
  float pad6 = 0.0f;
  std::array<int, 3> blocks{};
  int brick = 0;
  std::array<float, 3> texToBlock{};
  float pad7 = 0.0f;
  std::array<int, 3> dims{};
  int pad8 = 0;
  std::array<int, 3> grid{};
  int pad9 = 0;
  std::array<int, 3> slots{};
  int pad10 = 0;
  std::array<int, 3> slotSize{};
  int pad11 = 0;
  std::array<float, 3> cutLo{};
  float pad12 = 0.0f;
  std::array<float, 3> cutHi{};
  float pad13 = 0.0f;
  std::array<float, 4> gradMap{};
  std::array<float, 3> light{};
  float pad14 = 0.0f;
  std::array<float, 4> shadow{};
  std::array<float, 4> lightU{};
  std::array<float, 4> lightV{};
  std::array<float, 4> lightW{};
  std::array<std::array<float, 4>, 3> channelMap{};
  std::array<float, 4> channelGrad{};
  std::array<std::array<float, 16>, 3> channelMatrix{};  ///< column-major, as GLSL's mat4
  std::array<int, 4> pick{};
};
static_assert(sizeof(FrameUniforms) == 704, "std140: 44 rows of 16 bytes");

/// Each member of the block by its GLSL name and its offset in FrameUniforms (for the test).
struct FrameMember {
  const char* name;
  std::size_t offset;
};
inline constexpr std::array<FrameMember, 39> kFrameMembers{{
    {"uExtent", offsetof(FrameUniforms, extent)},
    {"uHalfHeight", offsetof(FrameUniforms, halfHeight)},
    {"uClipLo", offsetof(FrameUniforms, clipLo)},
    {"uAspect", offsetof(FrameUniforms, aspect)},
    {"uClipHi", offsetof(FrameUniforms, clipHi)},
    {"uDt", offsetof(FrameUniforms, dt)},
    {"uEye", offsetof(FrameUniforms, eye)},
    {"uErtThreshold", offsetof(FrameUniforms, ertThreshold)},
    {"uRight", offsetof(FrameUniforms, right)},
    {"uLabelRatio", offsetof(FrameUniforms, labelRatio)},
    {"uUp", offsetof(FrameUniforms, up)},
    {"uLabelIdScale", offsetof(FrameUniforms, labelIdScale)},
    {"uForward", offsetof(FrameUniforms, forward)},
    {"uLabelRowScale", offsetof(FrameUniforms, labelRowScale)},
    {"uViewport", offsetof(FrameUniforms, viewport)},
    {"uTableMap", offsetof(FrameUniforms, tableMap)},
    {"uBackground", offsetof(FrameUniforms, background)},
    {"uPhong", offsetof(FrameUniforms, phong)},
    {"uVoxel", offsetof(FrameUniforms, voxel)},
    {"uGradScale", offsetof(FrameUniforms, gradScale)},
    {"uBlocks", offsetof(FrameUniforms, blocks)},
    {"uBrick", offsetof(FrameUniforms, brick)},
    {"uTexToBlock", offsetof(FrameUniforms, texToBlock)},
    {"uDims", offsetof(FrameUniforms, dims)},
    {"uGrid", offsetof(FrameUniforms, grid)},
    {"uSlots", offsetof(FrameUniforms, slots)},
    {"uSlotSize", offsetof(FrameUniforms, slotSize)},
    {"uCutLo", offsetof(FrameUniforms, cutLo)},
    {"uCutHi", offsetof(FrameUniforms, cutHi)},
    {"uGradMap", offsetof(FrameUniforms, gradMap)},
    {"uLight", offsetof(FrameUniforms, light)},
    {"uShadow", offsetof(FrameUniforms, shadow)},
    {"uLightU", offsetof(FrameUniforms, lightU)},
    {"uLightV", offsetof(FrameUniforms, lightV)},
    {"uLightW", offsetof(FrameUniforms, lightW)},
    {"uChannelMap[0]", offsetof(FrameUniforms, channelMap)},
    {"uChannelGrad", offsetof(FrameUniforms, channelGrad)},
    {"uChannelMatrix[0]", offsetof(FrameUniforms, channelMatrix)},
    {"uPick", offsetof(FrameUniforms, pick)},
}};

}  // namespace tfs
