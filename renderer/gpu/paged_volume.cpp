// The GPU side of a streamed multiresolution volume: atlas slots, least recently used first out
// (the coarsest level's pinned), the page table, and the caster's PAGED variant's inputs.
#include "renderer/gpu/paged_volume.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "renderer/core/error.h"
#include "renderer/gpu/ray_caster.h"
#include "renderer/render/classification.h"

namespace tfs {

namespace {

/// The Paged block of interface.glsl (std140).
struct LevelsBlock {
  std::int32_t dims[8][4];
  std::int32_t grid[8][4];
  float scale[8][4];
  std::int32_t info[4];
};
static_assert(sizeof(LevelsBlock) == 400);

std::vector<std::array<int, 3>> levelDims(const zarr::Store& s) {
  std::vector<std::array<int, 3>> out;
  for (const zarr::Level& l : s.levels) {
    out.push_back(l.dims);
  }
  return out;
}

}  // namespace

void RayCaster::setPaged(GLuint pages, GLuint levels) {
  pagedPages_ = pages;
  pagedLevels_ = levels;
}

void RayCaster::checkPaged(const RenderSettings& settings) const {
  if (!paged()) {
    return;
  }
  const char* what = nullptr;
  if (settings.shadows.enabled && settings.mode == RenderMode::Composite) {
    what = "shadows";
  } else if (labelsActive()) {
    what = "a label map";
  } else if (!mix_.empty()) {
    what = "several channels";
  } else if (tableGradient_) {
    what = "a TF by value and gradient (2D)";
  }
  if (what != nullptr) {
    throw InputError(std::string("a streamed multiresolution volume does not yet carry ") + what);
  }
}

PagedVolume::PagedVolume(const zarr::Store& store, const PagedOptions& options)
    : layout_(PagedLayout::plan(levelDims(store), options.brick)), options_(options) {
  if (options.brick < 2 || !std::has_single_bit(static_cast<unsigned>(options.brick))) {
    throw InputError("a brick edge of " + std::to_string(options.brick) +
                     " cells: bricks are a power of two");
  }
  const zarr::Level& l0 = store.levels[0];
  type_ = l0.array.voxelType();
  for (const zarr::Level& l : store.levels) {
    if (l.array.voxelType() != type_) {
      throw InputError(store.root.string() + ": level " + l.array.folder.filename().string() +
                       " has another voxel type than level 0");
    }
  }
  header_.dims = l0.dims;
  header_.spacing = l0.spacing;
  header_.type = type_;
  header_.slope = store.slope;
  header_.intercept = store.intercept;
  header_.source = store.root.string();
  header_.modality = store.modality;
  header_.warnings = store.warnings;
  if (store.oriented) {
    header_.oriented = true;
    header_.directions = store.directions;
    header_.origin = store.origin;
    header_.orientation = "LPS from the OME-Zarr tfstudio key";
  }
  planAtlas();
  const PagedLevel& top = layout_.levels.back();
  if (!holdsAll_ && static_cast<std::size_t>(top.brickCount()) * 2 > slotCount_) {
    throw InputError(store.root.string() + ": its coarsest level (" + std::to_string(top.dims[0]) +
                     " x " + std::to_string(top.dims[1]) + " x " + std::to_string(top.dims[2]) +
                     ") needs " + std::to_string(top.brickCount()) + " bricks, more than half " +
                     "of the " + std::to_string(slotCount_) +
                     " that the GPU budget holds: give more --gpu-memory, or convert it with more "
                     "levels (tfstudio convert)");
  }
  const int edge = layout_.brick + 1;
  atlas_ = makeAtlasTexture(
      type_, {slotsPerAxis_[0] * edge, slotsPerAxis_[1] * edge, slotsPerAxis_[2] * edge});
  atlasId_ = atlas_.texture.id();
  slotInfo_.assign(slotCount_, Slot{});
  table_.assign(static_cast<std::size_t>(layout_.pageEntries()), 0u);
  slotOf_.assign(table_.size(), -1);
  pages_ = gl::createBuffer();
  glNamedBufferStorage(pages_.id(), static_cast<GLsizeiptr>(table_.size() * sizeof(std::uint32_t)),
                       nullptr, GL_DYNAMIC_STORAGE_BIT);
  levelsUbo_ = gl::createBuffer();
  glNamedBufferStorage(levelsUbo_.id(), sizeof(LevelsBlock), nullptr, GL_DYNAMIC_STORAGE_BIT);
  writeLevels();
  stream_ = std::make_unique<BrickStream>(store, layout_, options.hostBudget, 0, options.threads);
  double lo = 0.0;
  double hi = 0.0;
  pinCoarsest(lo, hi);
  if (store.hasRange) {
    header_.range = {store.rangeLo * store.slope + store.intercept,
                     store.rangeHi * store.slope + store.intercept};
  } else {
    header_.range = {lo * store.slope + store.intercept, hi * store.slope + store.intercept};
    if (layout_.levels.size() > 1) {
      header_.warnings.push_back(store.root.string() +
                                 ": the value range is the coarsest level's (the store lists no "
                                 "chunk ranges; tfstudio convert writes them)");
    }
  }
  if (header_.range[1] < header_.range[0]) {
    std::swap(header_.range[0], header_.range[1]);
  }
  glNamedBufferSubData(pages_.id(), 0,
                       static_cast<GLsizeiptr>(table_.size() * sizeof(std::uint32_t)),
                       table_.data());
  gl::checkErrors("paged volume set-up");
}

void PagedVolume::planAtlas() {
  // The atlas: as many slots of (B + 1)^3 voxels as the budget holds, at most 64 a side.
  const int edge = layout_.brick + 1;
  const std::uint64_t slotBytes = static_cast<std::uint64_t>(edge) * edge * edge * voxelSize(type_);
  GLint max3D = 256;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3D);
  const int perAxis = std::max(1, std::min(64, max3D / edge));
  // No more slots than the store has bricks: a small store takes only what it can fill.
  std::uint64_t bricks = 0;
  for (const PagedLevel& l : layout_.levels) {
    bricks += static_cast<std::uint64_t>(l.brickCount());
  }
  const std::uint64_t wanted = std::clamp<std::uint64_t>(options_.gpuBudget / slotBytes, 1,
                                                         std::max<std::uint64_t>(bricks, 1));
  // Rows and layers rounded down within the budget; up when the store's bricks are what bound
  // it (the budget then has room for the rounding).
  const bool byBricks = bricks * slotBytes <= options_.gpuBudget;
  holdsAll_ = byBricks;
  const auto share = [&](std::uint64_t per) {
    const std::uint64_t n = byBricks ? (wanted + per - 1) / per : wanted / per;
    return static_cast<int>(std::clamp<std::uint64_t>(n, 1, static_cast<std::uint64_t>(perAxis)));
  };
  slotsPerAxis_[0] = static_cast<int>(std::min<std::uint64_t>(perAxis, wanted));
  slotsPerAxis_[1] = share(static_cast<std::uint64_t>(slotsPerAxis_[0]));
  slotsPerAxis_[2] = share(static_cast<std::uint64_t>(slotsPerAxis_[0]) *
                           static_cast<std::uint64_t>(slotsPerAxis_[1]));
  slotCount_ = static_cast<std::size_t>(slotsPerAxis_[0]) *
               static_cast<std::size_t>(slotsPerAxis_[1]) *
               static_cast<std::size_t>(slotsPerAxis_[2]);
}

void PagedVolume::pinCoarsest(double& lo, double& hi) {
  // The coarsest level, on this thread: what every sample falls back on.
  lo = INFINITY;
  hi = -INFINITY;
  const int c = layout_.coarsest();
  const PagedLevel& top = layout_.levels.back();
  int slot = 0;
  for (int z = 0; z < top.grid[2]; ++z) {
    for (int y = 0; y < top.grid[1]; ++y) {
      for (int x = 0; x < top.grid[0]; ++x) {
        const LoadedBrick b = stream_->load({c, {x, y, z}});
        lo = std::min(lo, b.lo);
        hi = std::max(hi, b.hi);
        place(b, slot);
        slotInfo_[static_cast<std::size_t>(slot)].pinned = true;
        ++slot;
      }
    }
  }
}

PagedVolume::~PagedVolume() = default;

void PagedVolume::attach(RayCaster& caster) {
  BlockRanges blocks;
  blocks.blocks = {1, 1, 1};
  blocks.min = {static_cast<float>(header_.range[0])};
  blocks.max = {static_cast<float>(header_.range[1])};
  caster.adoptVolume(header_, std::move(atlas_), blocks);
  caster.setPaged(pages_.id(), levelsUbo_.id());
}

void PagedVolume::writeLevels() {
  LevelsBlock b{};
  for (std::size_t k = 0; k < layout_.levels.size(); ++k) {
    const PagedLevel& l = layout_.levels[k];
    for (std::size_t a = 0; a < 3; ++a) {
      b.dims[k][a] = l.dims[a];
      b.grid[k][a] = l.grid[a];
      b.scale[k][a] = static_cast<float>(l.scale[static_cast<int>(a)]);
    }
    b.dims[k][3] = l.offset;
  }
  b.info[0] = layout_.brick;
  b.info[1] = static_cast<std::int32_t>(std::countr_zero(static_cast<unsigned>(layout_.brick)));
  b.info[2] = 0;
  b.info[3] = static_cast<std::int32_t>(layout_.levels.size());
  glNamedBufferSubData(levelsUbo_.id(), 0, sizeof b, &b);
}

void PagedVolume::place(const LoadedBrick& b, int slot) {
  Slot& s = slotInfo_[static_cast<std::size_t>(slot)];
  if (s.used) {
    const int old = layout_.entry(s.key);
    table_[static_cast<std::size_t>(old)] = 0u;
    slotOf_[static_cast<std::size_t>(old)] = -1;
  }
  const int edge = layout_.brick + 1;
  const std::array<int, 3> at{(slot % slotsPerAxis_[0]) * edge,
                              (slot / slotsPerAxis_[0] % slotsPerAxis_[1]) * edge,
                              (slot / (slotsPerAxis_[0] * slotsPerAxis_[1])) * edge};
  uploadVoxels(atlasId_, type_, at, b.size, b.voxels.data());
  s.key = b.key;
  s.used = true;
  s.lastUse = frame_;
  const int e = layout_.entry(b.key);
  // The slot as its coordinates (each below 64): the shader needs no division to place it.
  const auto sx = static_cast<std::uint32_t>(slot % slotsPerAxis_[0]);
  const auto sy = static_cast<std::uint32_t>(slot / slotsPerAxis_[0] % slotsPerAxis_[1]);
  const auto sz = static_cast<std::uint32_t>(slot / (slotsPerAxis_[0] * slotsPerAxis_[1]));
  table_[static_cast<std::size_t>(e)] = 1u + (sx | sy << 10u | sz << 20u);
  slotOf_[static_cast<std::size_t>(e)] = slot;
}

int PagedVolume::freeSlot(std::uint64_t frame) {
  int best = -1;
  std::uint64_t oldest = frame;
  for (std::size_t i = 0; i < slotInfo_.size(); ++i) {
    const Slot& s = slotInfo_[i];
    if (!s.used) {
      return static_cast<int>(i);
    }
    if (!s.pinned && s.lastUse < oldest) {
      oldest = s.lastUse;
      best = static_cast<int>(i);
    }
  }
  return best;
}

PagedProgress PagedVolume::update(const Camera& camera, int width, int height) {
  ++frame_;
  PagedProgress p;
  const CameraFrame frame =
      inBoxFrame(resolveCamera(camera, header_.extent(), width, height), header_.boxToDisplay());
  const std::size_t pinned = static_cast<std::size_t>(layout_.levels.back().brickCount());
  const ViewNeeds needs = viewNeeds(layout_, frame, header_.extent(), options_.lodPixels,
                                    options_.lodFull, slotCount_ - pinned);
  std::copy(needs.wanted.begin(), needs.wanted.end(), table_.begin());
  p.levels = needs.bricksPerLevel;
  p.coarsened = needs.coarsened;
  p.needed = needs.bricks.size();
  std::vector<BrickKey> missing;
  for (const BrickKey& k : needs.bricks) {
    const int slot = slotOf_[static_cast<std::size_t>(layout_.entry(k))];
    if (slot >= 0) {
      slotInfo_[static_cast<std::size_t>(slot)].lastUse = frame_;
    } else {
      missing.push_back(k);
    }
  }
  // What arrived: into a free slot, or the one least recently used before this frame.
  std::vector<LoadedBrick> ready = std::move(held_);
  held_.clear();
  for (LoadedBrick& b : stream_->takeReady()) {
    ready.push_back(std::move(b));
  }
  std::size_t uploaded = 0;
  for (LoadedBrick& b : ready) {
    if (static_cast<int>(uploaded) >= options_.uploadsPerUpdate) {
      held_.push_back(std::move(b));  // the next update's share
      continue;
    }
    if (slotOf_[static_cast<std::size_t>(layout_.entry(b.key))] >= 0) {
      continue;
    }
    const int slot = freeSlot(frame_);
    if (slot < 0) {
      break;  // every slot holds a brick this frame reads
    }
    place(b, slot);
    ++uploaded;
  }
  // Those still missing, nearest first (the order of needs.bricks); those held back are read.
  std::vector<BrickKey> ask;
  std::size_t held = 0;
  for (const BrickKey& k : missing) {
    const bool waiting =
        std::any_of(held_.begin(), held_.end(), [&](const LoadedBrick& b) { return b.key == k; });
    if (slotOf_[static_cast<std::size_t>(layout_.entry(k))] < 0) {
      if (waiting) {
        ++held;
      } else {
        ask.push_back(k);
      }
    }
  }
  stream_->request(ask);
  p.uploaded = uploaded;
  p.resident = p.needed - ask.size() - held;
  p.converged = ask.empty() && held == 0;
  glNamedBufferSubData(pages_.id(), 0,
                       static_cast<GLsizeiptr>(table_.size() * sizeof(std::uint32_t)),
                       table_.data());
  return p;
}

}  // namespace tfs
