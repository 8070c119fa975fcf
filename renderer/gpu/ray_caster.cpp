// GPU ray caster: volume and TF table upload, uniforms from RenderSettings and Camera, one pass.
#include "renderer/gpu/ray_caster.h"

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
#include "renderer/gpu/program_cache.h"
#include "renderer/render/camera.h"
#include "renderer/render/classification.h"
#include "renderer/render/empty_space.h"
#include "renderer/render/shader_variant.h"
#include "renderer/render/table_lookup.h"
#include "renderer/tf/preintegration.h"

namespace tfs {

double RayCaster::maxSamplesPerRay(double step) const {
  const double diagonal = std::sqrt(glm::dot(extent_, extent_)) / std::max(voxelLength_, 1e-300);
  return diagonal / std::max(step, 1e-300) + 2.0;
}

void RayCaster::checkShadowLoops(const RenderSettings& settings) const {
  if (!settings.shadows.enabled || settings.shadows.mode != ShadowMode::Exact ||
      settings.mode != RenderMode::Composite) {
    return;
  }
  // Each sample's shadow ray takes up to as many samples as the longest camera ray, 16 per loop
  // iteration (light.glsl), against the 65535 iterations some drivers allow a shader in all; the
  // camera ray takes one segment an iteration back to front (march.glsl).
  const double n = maxSamplesPerRay(settings.step);
  if (n * (n / 16.0 + 2.0) + n > kMaxShadowIterations) {
    const double nMax = std::sqrt(16.0 * kMaxShadowIterations) - 40.0;
    char text[240];
    std::snprintf(text, sizeof text,
                  "step %g voxels: exact shadows march a shadow ray of up to %.0f samples from "
                  "each sample, more than the shader may loop; use a step of at least %.3g voxels "
                  "or --shadow-mode volume",
                  settings.step, n, settings.step * n / nMax);
    throw InputError(text);
  }
}

double RayCaster::minimumStep() const {
  const double diagonal = std::sqrt(glm::dot(extent_, extent_)) / std::max(voxelLength_, 1e-300);
  return diagonal / (kMaxSamplesPerRay - 2.0);
}

GLuint RayCaster::program(std::uint32_t key) { return programs_->get(key); }

std::vector<std::uint32_t> RayCaster::commonVariants() const {
  ShaderInputs base;
  base.unitExact = unitExact_;
  base.bricked = layout_.bricked;
  base.atlases = layout_.atlases;
  base.floatVolume = floatVolume_;
  return commonShaderKeys(base);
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

RayCaster::RayCaster(std::shared_ptr<ProgramCache> programs)
    : unitExact_(textureUnitFiltersExactly()),
      programs_(programs ? std::move(programs) : std::make_shared<ProgramCache>()),
      vao_(gl::createVertexArray()),
      tableTex_(gl::createTexture(GL_TEXTURE_1D)),
      counter_(gl::createBuffer()),
      frameBuffer_(gl::createBuffer()) {
  glNamedBufferStorage(frameBuffer_.id(), sizeof(FrameUniforms), nullptr, GL_DYNAMIC_STORAGE_BIT);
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

VolumeTexture RayCaster::adoptVolume(const Volume& volume, VolumeTexture texture,
                                     BlockRanges blocks) {
  VolumeTexture old{std::move(volumeTex_), std::move(atlases_), layout_, volumeScale_,
                    volumeBytes_};
  old.dims = dims_;
  old.type = volumeType_;
  volumeTex_ = std::move(texture.texture);
  atlases_ = std::move(texture.atlases);
  layout_ = texture.layout;
  volumeBytes_ = texture.bytes;
  volumeScale_ = texture.scale;
  volumeType_ = volume.type;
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
  ++volumeStamp_;
  mix_.clear();
  pagedPages_ = 0;
  pagedLevels_ = 0;
  clearLabels();
  return old;
}

void RayCaster::setLabels(const LabelMap& map) {
  if (map.dims != dims_ || map.ids.size() != static_cast<std::size_t>(dims_[0]) *
                                                 static_cast<std::size_t>(dims_[1]) *
                                                 static_cast<std::size_t>(dims_[2])) {
    throw InputError(map.source + ": the label map's grid is not the volume's");
  }
  GLint max3D = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  if (*std::max_element(dims_.begin(), dims_.end()) > max3D) {
    throw InputError(map.source + ": the label map is larger than this GL's 3D textures (" +
                     std::to_string(max3D) + " voxels a side)");
  }
  const bool bytes = map.maxId() <= 255;
  gl::Texture tex = gl::createTexture(GL_TEXTURE_3D);
  glTextureStorage3D(tex.id(), 1, bytes ? GL_R8 : GL_R16, dims_[0], dims_[1], dims_[2]);
  glTextureParameteri(tex.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(tex.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex.id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const std::size_t slice = static_cast<std::size_t>(dims_[0]) * static_cast<std::size_t>(dims_[1]);
  std::vector<std::uint8_t> narrow(bytes ? slice : 0);
  for (int z = 0; z < dims_[2]; ++z) {
    const std::uint16_t* src = map.ids.data() + slice * static_cast<std::size_t>(z);
    if (bytes) {
      std::transform(src, src + slice, narrow.begin(),
                     [](std::uint16_t id) { return static_cast<std::uint8_t>(id); });
      glTextureSubImage3D(tex.id(), 0, 0, 0, z, dims_[0], dims_[1], 1, GL_RED, GL_UNSIGNED_BYTE,
                          narrow.data());
    } else {
      glTextureSubImage3D(tex.id(), 0, 0, 0, z, dims_[0], dims_[1], 1, GL_RED, GL_UNSIGNED_SHORT,
                          src);
    }
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl::checkErrors("label map upload");
  labelsTex_ = std::move(tex);
  labelMaxId_ = map.maxId();
  uploadLabelTable();
}

void RayCaster::clearLabels() {
  labelsTex_ = gl::Texture{};
  labelTableTex_ = gl::Texture{};
  labelMaxId_ = 0;
  labelTableRows_ = 0;
  labelFactors_ = false;
  ++labelStamp_;
}

void RayCaster::setLabelTable(const LabelTable& table, LabelMode mode) {
  if (table == labelTable_ && mode == labelMode_ && (labelTableTex_ || !labelsTex_)) {
    return;
  }
  labelTable_ = table;
  labelMode_ = mode;
  uploadLabelTable();
}

void RayCaster::uploadLabelTable() {
  ++labelStamp_;
  if (!labelsTex_) {
    return;
  }
  int rows = 0;
  const std::vector<float> texels = labelTableTexels(labelTable_, labelMaxId_, rows);
  labelFactors_ = false;
  for (std::size_t i = 3; i < texels.size(); i += 4) {
    labelFactors_ = labelFactors_ || (texels[i] > 0.0f && texels[i] < 1.0f);
  }
  if (!labelTableTex_ || rows != labelTableRows_) {
    labelTableTex_ = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(labelTableTex_.id(), 1, GL_RGBA32F, kLabelTableWidth, rows);
    glTextureParameteri(labelTableTex_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(labelTableTex_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    // labelEntry finds the column of id % 256 by this wrap.
    glTextureParameteri(labelTableTex_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
    labelTableRows_ = rows;
  }
  glTextureSubImage2D(labelTableTex_.id(), 0, 0, 0, kLabelTableWidth, rows, GL_RGBA, GL_FLOAT,
                      texels.data());
}

std::array<double, 2> RayCaster::tableDomain() const { return tableDomainFor(range_); }

void RayCaster::updateTable(const TransferFunction& tf, const RenderSettings& settings) {
  checkClassification(tf, settings);
  const BakeSettings bake = tableBakeSettings(tf, settings);
  const bool pre = preIntegrated(settings);
  const bool gradient = tf.usesGradient();
  const int size =
      pre ? kPreIntegratedEntries : (gradient ? kGradientTableValues : tableEntries(settings));
  if (tableValid_ && tableTf_ == &tf && tableTfVersion_ == tf.version() && tableSize_ == size &&
      tablePreIntegrated_ == pre && tableGradient_ == gradient && tableRange_ == range_ &&
      tableBake_.step == bake.step && tableBake_.referenceStep == bake.referenceStep &&
      tableBake_.opacityCorrection == bake.opacityCorrection &&
      tableBake_.associated == bake.associated) {
    // The labels are part of what the light volume classifies by.
    const std::uint64_t labels = labelsActive() ? labelStamp_ : 0;
    if (classKey_.labels != labels) {
      classKey_.labels = labels;
      ++classStamp_;
    }
    return;
  }
  const auto domain = tableDomain();
  if (pre) {
    uploadPreIntegrated(tf, bake, size);
  } else if (gradient) {
    upload2D(tf, bake);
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
  tableGradient_ = gradient;
  tableRange_ = range_;
  tableBake_ = bake;
  tableValid_ = true;
  // What T_L depends on: not the step while opacity correction keeps κ.
  const ClassKey now{&tf,
                     tf.version(),
                     gradient,
                     pre,
                     range_,
                     bake.referenceStep,
                     bake.opacityCorrection,
                     bake.opacityCorrection ? 0.0 : bake.step,
                     labelsActive() ? labelStamp_ : 0};
  if (!(now == classKey_)) {
    classKey_ = now;
    ++classStamp_;
  }
}

void RayCaster::upload2D(const TransferFunction& tf, const BakeSettings& bake) {
  const auto domain = tableDomain();
  tableGHi_ = gradientDomainFor(blocks_.gradientMax);
  const BakedTable2D table = tf.bake2D(kGradientTableValues, kGradientTableGradients, domain[0],
                                       domain[1], tableGHi_, bake, range_[0], range_[1]);
  if (!table2DTex_) {
    table2DTex_ = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(table2DTex_.id(), 1, GL_RGBA32F, table.nv, table.ng);
    glTextureParameteri(table2DTex_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(table2DTex_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(table2DTex_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(table2DTex_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  glTextureSubImage2D(table2DTex_.id(), 0, 0, 0, table.nv, table.ng, GL_RGBA, GL_FLOAT,
                      table.rgba.data());
  if (occupancy_) {
    bool rebuilt = false;
    const LeapCache::Leaps occ = leapCache_.leaps(blocks_, table, &rebuilt);
    if (rebuilt) {
      glNamedBufferSubData(occupancy_.id(), 0, static_cast<GLsizeiptr>(occ->size()), occ->data());
    }
  }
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

void RayCaster::bindOccupancy() const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1,
                   !mix_.empty() && mixSkipping_ ? mixOccupancy_.id() : occupancy_.id());
}

void RayCaster::bindBricks() const {
  for (std::size_t a = 0; a < atlases_.size(); ++a) {
    glBindTextureUnit(3 + static_cast<GLuint>(a), atlases_[a].id());
  }
}

FrameUniforms RayCaster::frameUniforms(const RenderSettings& settings, const CameraFrame& frame,
                                       const Viewport& viewport, const glm::dvec3& tableMap) const {
  auto v3 = [](const glm::dvec3& v) {
    return std::array<float, 3>{static_cast<float>(v.x), static_cast<float>(v.y),
                                static_cast<float>(v.z)};
  };
  FrameUniforms u;
  u.extent = v3(extent_);
  // Crop planes in voxel units from the low corner become box coordinates.
  glm::dvec3 clipLo;
  glm::dvec3 clipHi;
  clipBounds(extent_, dims_, settings.crop, clipLo, clipHi);
  if (settings.cropInverse) {
    // The crop box is cut out: rays enter and leave the whole box and skip the crop box.
    u.cutLo = v3(clipLo);
    u.cutHi = v3(clipHi);
    clipBounds(extent_, dims_, std::nullopt, clipLo, clipHi);
  }
  u.clipLo = v3(clipLo);
  u.clipHi = v3(clipHi);
  u.eye = v3(frame.eye);
  u.right = v3(frame.right);
  u.up = v3(frame.up);
  u.forward = v3(frame.forward);
  u.halfHeight = static_cast<float>(frame.halfHeight);
  u.aspect = static_cast<float>(frame.aspect);
  u.viewport = {static_cast<float>(viewport.x), static_cast<float>(viewport.y),
                static_cast<float>(viewport.width), static_cast<float>(viewport.height)};
  u.dt = static_cast<float>(settings.step * voxelLength_);
  u.tableMap = v3(tableMap);
  u.ertThreshold = static_cast<float>(settings.ertThreshold);
  u.labelRatio = tableBake_.opacityCorrection
                     ? static_cast<float>(tableBake_.step / tableBake_.referenceStep)
                     : 1.0f;
  u.labelIdScale = labelMaxId_ <= 255 ? 255.0f : 65535.0f;
  u.labelRowScale = labelTableRows_ > 0 ? 1.0f / static_cast<float>(labelTableRows_) : 1.0f;
  u.background = v3(settings.background);
  u.phong = {static_cast<float>(settings.shading.ambient),
             static_cast<float>(settings.shading.diffuse),
             static_cast<float>(settings.shading.specular),
             static_cast<float>(settings.shading.shininess)};
  const glm::dvec3 dims(dims_[0], dims_[1], dims_[2]);
  u.voxel = v3(1.0 / dims);
  u.gradScale = v3(dims / extent_ * texToData_[0]);
  u.texToBlock = v3(dims / static_cast<double>(BlockRanges::kBlock));
  u.blocks = blocks_.blocks;
  u.dims = dims_;
  u.brick = layout_.brick;
  u.grid = layout_.grid;
  u.slots = layout_.slots;
  u.slotSize = layout_.slot;
  const auto ng = static_cast<double>(kGradientTableGradients);
  u.gradMap = {static_cast<float>((ng - 1.0) / (ng * tableGHi_)), static_cast<float>(0.5 / ng),
               0.5f, 0.0f};
  const Shadows& sh = settings.shadows;
  u.light = v3(lightDirection(sh.light, frame.forward, frame.right, frame.up, boxToDisplay_));
  u.shadow = {static_cast<float>(sh.ambient), static_cast<float>(1.0 - sh.ambient),
              static_cast<float>(sh.anisotropy), 0.0f};
  if (sh.enabled && sh.mode == ShadowMode::Volume) {
    // Only the light volume's variants read these.
    const LightGrid grid = lightGridOf(u);
    u.shadow[3] = static_cast<float>(grid.texel);
    u.lightU = grid.rows[0];
    u.lightV = grid.rows[1];
    u.lightW = grid.rows[2];
  }
  return u;
}

LightGrid RayCaster::lightGridOf(const FrameUniforms& u) const {
  const auto d3 = [](const std::array<float, 3>& v) { return glm::dvec3(v[0], v[1], v[2]); };
  return lightGridFor(d3(u.light), d3(u.clipLo), d3(u.clipHi), voxelLength_, lightTexels_);
}

void RayCaster::updateLightVolume(std::uint32_t key, const FrameUniforms& u) {
  LightVolumeInputs in;
  in.passKey = lightPassKey(key);
  in.volumeStamp = volumeStamp_;
  in.classStamp = classStamp_;
  in.texels = lightTexels_;
  in.light = u.light;
  in.clipLo = u.clipLo;
  in.clipHi = u.clipHi;
  in.cutLo = u.cutLo;
  in.cutHi = u.cutHi;
  in.voxel = static_cast<float>(voxelLength_);
  light_.update(in, lightGridOf(u), program(in.passKey));
  glBindTextureUnit(13, light_.texture());
}

ShaderInputs RayCaster::shaderInputs(const RenderSettings& settings, bool orthographic,
                                     bool countSamples) const {
  ShaderInputs in = shaderInputsFor(settings);
  in.unitExact = unitExact_;
  in.bricked = layout_.bricked;
  in.atlases = layout_.atlases;
  in.ceiling = ceiling_;
  in.orthographic = orthographic;
  in.countSamples = countSamples;
  in.longRays = maxSamplesPerRay(settings.step) > kPlainLoopSamples;
  in.floatVolume = floatVolume_;
  in.gradientTf = tableGradient_;
  in.shadowNear = !previewLight_;
  in.labels = labelsActive();
  in.labelFactors = labelFactors_;
  in.mixChannels = static_cast<int>(mix_.size());
  in.mixFused = std::any_of(mix_.begin(), mix_.end(), [](const MixInput& c) { return c.fused; });
  in.mixPacked = !mix_.empty() && mixPacked_ != 0;
  // The mix's blocks are skipped only through the leaps of every channel together.
  in.skipping = in.skipping && (mix_.empty() || mixSkipping_);
  in.paged = paged();
  return in;
}

void RayCaster::setUpFrame(const TransferFunction& tf, const RenderSettings& settings,
                           const Camera& camera, const Viewport& viewport, bool countSamples) {
  if (!(settings.step > 0.0) || maxSamplesPerRay(settings.step) > kMaxSamplesPerRay) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "step %g voxels: below the smallest step this volume allows, %.3g (no ray may "
                  "take more than %.0f samples)",
                  settings.step, minimumStep(), kMaxSamplesPerRay);
    throw InputError(text);
  }
  checkShadowLoops(settings);
  checkPaged(settings);
  updateTable(tf, settings);
  if (!mix_.empty() && settings.mode == RenderMode::Composite) {
    checkMix(settings);
    updateMixOccupancy();
  }
  // Rays march in the box's own frame: an oriented (even oblique) volume needs only its rotation.
  const CameraFrame frame =
      inBoxFrame(resolveCamera(camera, extent_, viewport.width, viewport.height), boxToDisplay_);
  const glm::dvec3 tableMap = tableMapping(tableDomain(), texToData_[0], texToData_[1], tableSize_);

  const std::uint32_t key = shaderKey(shaderInputs(settings, frame.orthographic, countSamples));
  const GLuint p = program(key);
  glUseProgram(p);
  FrameUniforms u = frameUniforms(settings, frame, viewport, tableMap);
  mixUniforms(u);
  glNamedBufferSubData(frameBuffer_.id(), 0, sizeof u, &u);
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, frameBuffer_.id());

  if (countSamples) {
    const GLuint zero[6] = {0, 0, 0, 0, 0, 0};
    glNamedBufferSubData(counter_.id(), 0, sizeof zero, zero);
  }
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, counter_.id());
  glBindTextureUnit(0, volumeTex_.id());
  glBindTextureUnit(1, tableTex_.id());
  if (tableGradient_) {
    glBindTextureUnit(12, table2DTex_.id());
  }
  if (keyUsesPreIntegration(key)) {
    glBindTextureUnit(11, preTables_[preActive_].texture.id());
  }
  if (labelsActive()) {
    glBindTextureUnit(14, labelsTex_.id());
    glBindTextureUnit(15, labelTableTex_.id());
  }
  bindMix();
  bindOccupancy();
  bindBricks();
  if (paged()) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, pagedPages_);
    glBindBufferBase(GL_UNIFORM_BUFFER, 1, pagedLevels_);
  }
  if (keyUsesLightVolume(key)) {
    updateLightVolume(key, u);
    glUseProgram(p);
  }
}

void RayCaster::buildLightVolume(const TransferFunction& tf, const RenderSettings& settings,
                                 const Camera& camera, const Viewport& viewport) {
  if (!volumeTex_ || viewport.width <= 0 || viewport.height <= 0) {
    return;
  }
  light_.invalidate();
  setUpFrame(tf, settings, camera, viewport, false);
  glUseProgram(0);
}

RenderStats RayCaster::render(const TransferFunction& tf, const RenderSettings& settings,
                              const Camera& camera, const Viewport& viewport, bool countSamples) {
  RenderStats stats;
  if (!volumeTex_ || viewport.width <= 0 || viewport.height <= 0) {
    return stats;
  }
  setUpFrame(tf, settings, camera, viewport, countSamples);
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
