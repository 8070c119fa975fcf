// GPU ray caster: volume and TF table upload, uniforms from RenderSettings and Camera, one pass.
#include "renderer/render/ray_caster.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <string>

#include "renderer/core/error.h"
#include "renderer/core/resources.h"
#include "renderer/render/camera.h"
#include "renderer/render/classification.h"
#include "renderer/render/empty_space.h"
#include "renderer/render/shader_variant.h"
#include "renderer/tf/preintegration.h"

namespace tfs {

double RayCaster::maxSamplesPerRay(double step) const {
  const double diagonal = std::sqrt(glm::dot(extent_, extent_)) / std::max(voxelLength_, 1e-300);
  return diagonal / std::max(step, 1e-300) + 2.0;
}

double RayCaster::minimumStep() const {
  const double diagonal = std::sqrt(glm::dot(extent_, extent_)) / std::max(voxelLength_, 1e-300);
  return diagonal / (kMaxSamplesPerRay - 2.0);
}

GLuint RayCaster::program(std::uint32_t key) {
  auto it = programs_.find(key);
  if (it != programs_.end()) {
    return it->second.id();
  }
  const std::string_view source = resource("raycast.frag");
  const auto eol = source.find('\n');  // after "#version 450 core"
  std::string text(source.substr(0, eol + 1));
  text += shaderDefines(key);
  text += "#line 2\n";
  text += source.substr(eol + 1);
  gl::Program p = gl::buildProgram("raycast.frag (" + describeShaderKey(key) + ")",
                                   resource("fullscreen.vert"), text);
  const GLuint id = p.id();
  programs_.emplace(key, std::move(p));
  return id;
}

void RayCaster::createOccupancyBuffer() {
  // One byte per block, x fastest, in 32-bit words (the shader reads words and shifts).
  const auto count = static_cast<std::size_t>(blocks_.blocks[0]) *
                     static_cast<std::size_t>(blocks_.blocks[1]) *
                     static_cast<std::size_t>(blocks_.blocks[2]);
  occupancy_ = gl::createBuffer();
  glNamedBufferStorage(occupancy_.id(),
                       static_cast<GLsizeiptr>(std::max<std::size_t>((count + 3) / 4 * 4, 4)),
                       nullptr, GL_DYNAMIC_STORAGE_BIT);
  leapCache_.clear();  // a new buffer to fill
}

void RayCaster::updateOccupancy(const BakedTable& table) {
  if (!occupancy_) {
    return;
  }
  bool rebuilt = false;
  const LeapCache::Leaps occ = leapCache_.leaps(blocks_, table, &rebuilt);
  if (!rebuilt) {
    return;  // a colour edit: the same entries visible, the same leaps
  }
  glNamedBufferSubData(occupancy_.id(), 0, static_cast<GLsizeiptr>(occ->size()), occ->data());
}

RayCaster::RayCaster()
    : unitExact_(textureUnitFiltersExactly()),
      vao_(gl::createVertexArray()),
      tableTex_(gl::createTexture(GL_TEXTURE_1D)),
      counter_(gl::createBuffer()) {
  glNamedBufferStorage(counter_.id(), 6 * sizeof(GLuint), nullptr,
                       GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
  // Build the default variant now, so a broken shader fails at setup, not in the first frame.
  program(shaderKey(ShaderInputs{}));
  gl::checkErrors("RayCaster setup");
}

void RayCaster::setVolume(const Volume& volume, BlockRanges blocks, int maxBrick) {
  adoptVolume(volume, makeVolumeTexture(volume, maxBrick), std::move(blocks));
}

void RayCaster::consumeVolume(Volume& volume, int maxBrick) {
  BlockRanges blocks = computeBlockRanges(volume);  // before the voxels go
  VolumeTexture texture = uploadVolume(volume, maxBrick, true);
  std::vector<std::uint8_t>().swap(volume.data);
  adoptVolume(volume, std::move(texture), std::move(blocks));
}

void RayCaster::adoptVolume(const Volume& volume, VolumeTexture texture, BlockRanges blocks) {
  volumeTex_ = std::move(texture.texture);
  atlases_ = std::move(texture.atlases);
  layout_ = texture.layout;
  volumeBytes_ = texture.bytes;
  blocks_ = blocks.empty() ? computeBlockRanges(volume) : std::move(blocks);
  createOccupancyBuffer();
  extent_ = volume.extent();
  boxToDisplay_ = volume.boxToDisplay();
  dims_ = volume.dims;
  voxelLength_ = volume.voxelLength();
  range_ = volume.range;
  floatVolume_ = volume.type == VoxelType::Float32;
  texToData_[0] = texture.scale * volume.slope;
  texToData_[1] = volume.intercept;
  tableValid_ = false;
}

std::array<double, 2> RayCaster::tableDomain() const { return tableDomainFor(range_); }

namespace {
/// The shader's uTableMap: table coordinate = (texture value * z) * x + y, that is
/// ((data - lo) / (hi - lo) * (n - 1) + 0.5) / n with data = texture value * a + b.
/// Float data spanning ~1e38 has a slope near 1e-38, below the smallest normal float, which a
/// GPU flushes to 0 (every sample would classify as the lowest value): the texture value is then
/// first scaled by z = 2^-64 (exact; values up to 3.4e38 stay normal), and the slope by 2^64.
glm::dvec3 tableMapping(const std::array<double, 2>& domain, double a, double b, int tableSize) {
  const auto n = static_cast<double>(tableSize);
  const double k = (n - 1.0) / (n * (domain[1] - domain[0]));
  glm::dvec3 map(a * k, (b - domain[0]) * k + 0.5 / n, 1.0);
  if (map.x != 0.0 && std::abs(map.x) < 0x1p-60) {
    map.z = 0x1p-64;
    map.x /= map.z;
  }
  return map;
}
}  // namespace

void RayCaster::updateTable(const TransferFunction& tf, const RenderSettings& settings) {
  const BakeSettings bake = tableBakeSettings(tf, settings);
  const bool pre = preIntegrated(settings);
  const int size = pre ? kPreIntegratedEntries : tableEntries(settings);
  if (tableValid_ && tableTf_ == &tf && tableTfVersion_ == tf.version() && tableSize_ == size &&
      tablePreIntegrated_ == pre && tableRange_ == range_ && tableBake_.step == bake.step &&
      tableBake_.referenceStep == bake.referenceStep &&
      tableBake_.opacityCorrection == bake.opacityCorrection &&
      tableBake_.associated == bake.associated) {
    return;
  }
  const auto domain = tableDomain();
  if (pre) {
    uploadPreIntegrated(tf, bake, size);
  } else {
    const BakedTable table = tf.bake(size, domain[0], domain[1], bake, range_[0], range_[1]);
    if (tableSize_ != size || tablePreIntegrated_) {
      tableTex_ = gl::createTexture(GL_TEXTURE_1D);
      glTextureStorage1D(tableTex_.id(), 1, GL_RGBA32F, size);
      glTextureParameteri(tableTex_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(tableTex_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTextureParameteri(tableTex_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    }
    glTextureSubImage1D(tableTex_.id(), 0, 0, size, GL_RGBA, GL_FLOAT, table.rgba.data());
    updateOccupancy(table);
  }
  tableTf_ = &tf;
  tableTfVersion_ = tf.version();
  tableSize_ = size;
  tablePreIntegrated_ = pre;
  tableRange_ = range_;
  tableBake_ = bake;
  tableValid_ = true;
}

void RayCaster::uploadPreIntegrated(const TransferFunction& tf, const BakeSettings& bake,
                                    int size) {
  const auto domain = tableDomain();
  // The TF itself, then the segments integrated through it (without correction one reference step
  // long, so that a homogeneous segment keeps the TF's opacity, as post-classification's "off").
  const BakedTable raw =
      tf.bake(size, domain[0], domain[1], preIntegrationRawBake(bake), range_[0], range_[1]);
  const double length = preIntegrationLength(bake);
  auto same = [&](const PreTable& t) {
    return t.texture && t.tf == &tf && t.tfVersion == tf.version() && t.range == range_ &&
           t.length == length && t.associated == bake.associated && t.size == size;
  };
  std::size_t slot = same(preTables_[0]) ? 0 : (same(preTables_[1]) ? 1 : 2);
  if (slot == 2) {
    slot = preTables_[0].lastUse <= preTables_[1].lastUse ? 0 : 1;  // the least recently used
    PreTable& t = preTables_[slot];
    const PreIntegratedTable table = preIntegrate(raw, length, bake.associated);
    if (!t.texture || t.size != size) {
      t.texture = gl::createTexture(GL_TEXTURE_2D);
      glTextureStorage2D(t.texture.id(), 1, GL_RGBA32F, size, size);
      glTextureParameteri(t.texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTextureParameteri(t.texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTextureParameteri(t.texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glTextureSubImage2D(t.texture.id(), 0, 0, 0, size, size, GL_RGBA, GL_FLOAT, table.rgba.data());
    t.tf = &tf;
    t.tfVersion = tf.version();
    t.range = range_;
    t.length = length;
    t.associated = bake.associated;
    t.size = size;
  }
  preTables_[slot].lastUse = ++preUses_;
  preActive_ = slot;
  // A segment between two values of a block with every entry in its range (± 1) at opacity 0
  // integrates to exactly 0 in the 2D table too: the occupancy from the 1D table holds.
  updateOccupancy(raw);
}

RenderStats RayCaster::readCounters() const {
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint counts[6] = {0, 0, 0, 0, 0, 0};
  glGetNamedBufferSubData(counter_.id(), 0, sizeof counts, counts);
  RenderStats stats;
  stats.samples = (static_cast<std::uint64_t>(counts[1]) << 32) | counts[0];
  stats.rays = counts[2];
  stats.samplesSkipped = (static_cast<std::uint64_t>(counts[4]) << 32) | counts[3];
  stats.raysTerminated = counts[5];
  return stats;
}

void RayCaster::bindOccupancy(GLuint program) const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, occupancy_.id());
  const glm::vec3 texToBlock =
      glm::dvec3(dims_[0], dims_[1], dims_[2]) / static_cast<double>(BlockRanges::kBlock);
  glUniform3f(glGetUniformLocation(program, "uTexToBlock"), texToBlock.x, texToBlock.y,
              texToBlock.z);
  glUniform3i(glGetUniformLocation(program, "uBlocks"), blocks_.blocks[0], blocks_.blocks[1],
              blocks_.blocks[2]);
}

void RayCaster::bindBricks(GLuint program) const {
  if (!layout_.bricked) {
    return;
  }
  auto seti3 = [program](const char* name, const std::array<int, 3>& v) {
    glUniform3i(glGetUniformLocation(program, name), v[0], v[1], v[2]);
  };
  seti3("uDims", dims_);
  glUniform1i(glGetUniformLocation(program, "uBrick"), layout_.brick);
  seti3("uGrid", layout_.grid);
  seti3("uSlots", layout_.slots);
  seti3("uSlotSize", layout_.slot);
  for (std::size_t a = 0; a < atlases_.size(); ++a) {
    glBindTextureUnit(3 + static_cast<GLuint>(a), atlases_[a].id());
  }
}

ShaderInputs RayCaster::shaderInputs(const RenderSettings& settings, bool orthographic,
                                     bool countSamples) const {
  ShaderInputs in;
  in.exactFiltering = settings.exactFiltering;
  in.unitExact = unitExact_;
  in.bricked = layout_.bricked;
  in.atlases = layout_.atlases;
  in.shading = settings.shading.enabled;
  in.mip = settings.mode == RenderMode::MaximumIntensity;
  in.backToFront = settings.compositing == Compositing::BackToFront;
  in.earlyTermination = settings.earlyTermination;
  in.ertBelowOne = settings.ertThreshold < 1.0;
  in.ceiling = ceiling_;
  in.jitter = settings.jitter;
  in.associated = settings.associated;
  in.orthographic = orthographic;
  in.countSamples = countSamples;
  in.longRays = maxSamplesPerRay(settings.step) > kPlainLoopSamples;
  in.skipping = settings.emptySpaceSkipping;
  in.preIntegrated = preIntegrated(settings);
  in.floatVolume = floatVolume_;
  return in;
}

RenderStats RayCaster::render(const TransferFunction& tf, const RenderSettings& settings,
                              const Camera& camera, const Viewport& viewport, bool countSamples) {
  RenderStats stats;
  if (!volumeTex_ || viewport.width <= 0 || viewport.height <= 0) {
    return stats;
  }
  if (!(settings.step > 0.0) || maxSamplesPerRay(settings.step) > kMaxSamplesPerRay) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "step %g voxels: below the smallest step this volume allows, %.3g (no ray may "
                  "take more than %.0f samples)",
                  settings.step, minimumStep(), kMaxSamplesPerRay);
    throw InputError(text);
  }
  updateTable(tf, settings);
  // Rays march in the box's own frame: an oriented (even oblique) volume needs only its rotation.
  const CameraFrame frame =
      inBoxFrame(resolveCamera(camera, extent_, viewport.width, viewport.height), boxToDisplay_);
  const glm::dvec3 tableMap = tableMapping(tableDomain(), texToData_[0], texToData_[1], tableSize_);

  const std::uint32_t key = shaderKey(shaderInputs(settings, frame.orthographic, countSamples));
  const GLuint p = program(key);
  glUseProgram(p);
  auto loc = [p](const char* name) { return glGetUniformLocation(p, name); };
  glUniform3f(loc("uExtent"), static_cast<float>(extent_.x), static_cast<float>(extent_.y),
              static_cast<float>(extent_.z));
  auto set3 = [&](const char* name, const glm::dvec3& v) {
    glUniform3f(loc(name), static_cast<float>(v.x), static_cast<float>(v.y),
                static_cast<float>(v.z));
  };
  // Crop planes in voxel units from the low corner become box coordinates.
  glm::dvec3 clipLo;
  glm::dvec3 clipHi;
  clipBounds(extent_, dims_, settings.crop, clipLo, clipHi);
  set3("uClipLo", clipLo);
  set3("uClipHi", clipHi);
  set3("uEye", frame.eye);
  set3("uRight", frame.right);
  set3("uUp", frame.up);
  set3("uForward", frame.forward);
  glUniform1f(loc("uHalfHeight"), static_cast<float>(frame.halfHeight));
  glUniform1f(loc("uAspect"), static_cast<float>(frame.aspect));
  glUniform4f(loc("uViewport"), static_cast<float>(viewport.x), static_cast<float>(viewport.y),
              static_cast<float>(viewport.width), static_cast<float>(viewport.height));
  glUniform1f(loc("uDt"), static_cast<float>(settings.step * voxelLength_));
  set3("uTableMap", tableMap);
  glUniform1f(loc("uErtThreshold"), static_cast<float>(settings.ertThreshold));
  set3("uBackground", settings.background);
  glUniform4f(loc("uPhong"), static_cast<float>(settings.shading.ambient),
              static_cast<float>(settings.shading.diffuse),
              static_cast<float>(settings.shading.specular),
              static_cast<float>(settings.shading.shininess));
  set3("uVoxel", glm::dvec3(1.0 / dims_[0], 1.0 / dims_[1], 1.0 / dims_[2]));
  set3("uGradScale", glm::dvec3(dims_[0], dims_[1], dims_[2]) / extent_ * texToData_[0]);

  if (countSamples) {
    const GLuint zero[6] = {0, 0, 0, 0, 0, 0};
    glNamedBufferSubData(counter_.id(), 0, sizeof zero, zero);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, counter_.id());
  glBindTextureUnit(0, volumeTex_.id());
  glBindTextureUnit(1, tableTex_.id());
  if (keyUsesPreIntegration(key)) {
    glBindTextureUnit(11, preTables_[preActive_].texture.id());
  }
  bindOccupancy(p);
  bindBricks(p);
  glBindFramebuffer(GL_FRAMEBUFFER, viewport.framebuffer);
  glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  if (viewport.tiled) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(viewport.x + viewport.tile[0], viewport.y + viewport.tile[1], viewport.tile[2],
              viewport.tile[3]);
  } else {
    glDisable(GL_SCISSOR_TEST);
  }
  glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_SCISSOR_TEST);

  if (countSamples) {
    stats = readCounters();
  }
  return stats;
}

}  // namespace tfs
