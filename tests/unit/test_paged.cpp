// Streaming a multiresolution store (docs/contract.md §12), without GL: the bricks of each level,
// the level each part of a view needs, coarsening within a budget, and bricks assembled from the
// chunks they cross (their aprons included), on the background readers.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <set>

#include "renderer/formats/volume/brick_stream.h"
#include "renderer/formats/volume/volume_loader.h"
#include "renderer/formats/volume/zarr.h"
#include "renderer/formats/volume/zarr_write.h"
#include "renderer/render/camera.h"
#include "renderer/render/paged_layout.h"
#include "test_support.h"

namespace tfs {
namespace {
namespace fs = std::filesystem;

TEST(PagedLayout, BricksOfEachLevelWithTheirPageEntries) {
  const PagedLayout p = PagedLayout::plan({{100, 64, 33}, {50, 32, 17}, {25, 16, 9}}, 32);
  ASSERT_EQ(p.levels.size(), 3u);
  // 99 cells -> 4 bricks, 63 -> 2, 32 -> 1 (33 voxels: one brick with its apron).
  EXPECT_EQ(p.levels[0].grid, (std::array<int, 3>{4, 2, 1}));
  EXPECT_EQ(p.levels[2].grid, (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(p.levels[0].offset, 8);  // after the 8 wanted levels
  EXPECT_EQ(p.levels[1].offset, 16);
  EXPECT_EQ(p.pageEntries(), 16 + 2 + 1);
  EXPECT_EQ(p.brickVoxels({0, {3, 1, 0}}), (std::array<int, 3>{4, 32, 33}));
  EXPECT_EQ(p.brickVoxels({0, {0, 0, 0}}), (std::array<int, 3>{33, 33, 33}));
  EXPECT_DOUBLE_EQ(p.levels[2].scale.x, 25.0);  // 100 / 4
}

CameraFrame frameOf(const Camera& c, const glm::dvec3& extent, int size) {
  return resolveCamera(c, extent, size, size);
}

TEST(PagedLayout, AFullViewWantsLevelZeroEverywhere) {
  const PagedLayout p = PagedLayout::plan({{128, 128, 128}, {64, 64, 64}, {32, 32, 32}}, 32);
  const glm::dvec3 extent(128.0);
  const ViewNeeds n = viewNeeds(p, frameOf(Camera{}, extent, 64), extent, 1.0, true, 100000);
  EXPECT_TRUE(std::all_of(n.wanted.begin(), n.wanted.end(), [](int w) { return w == 0; }));
  EXPECT_EQ(n.bricks.size(), 64u);  // 4^3 bricks at level 0, every one in view
  EXPECT_EQ(n.bricksPerLevel[0], 64);
  EXPECT_FALSE(n.coarsened);
}

TEST(PagedLayout, TheLevelFollowsThePixelsAVoxelCovers) {
  const PagedLayout p = PagedLayout::plan({{128, 128, 128}, {64, 64, 64}, {32, 32, 32}}, 32);
  const glm::dvec3 extent(128.0);
  // 128 voxels across about 64 / sqrt(3) pixels: a voxel is far less than a pixel: coarser.
  const ViewNeeds small = viewNeeds(p, frameOf(Camera{}, extent, 64), extent, 1.0, false, 100000);
  // At 1024 pixels a level-0 voxel covers more than one: level 0 near the eye.
  const ViewNeeds big = viewNeeds(p, frameOf(Camera{}, extent, 1024), extent, 1.0, false, 100000);
  const int smallMin = *std::min_element(small.wanted.begin(), small.wanted.end());
  EXPECT_GE(smallMin, 1);
  EXPECT_EQ(*std::min_element(big.wanted.begin(), big.wanted.end()), 0);
  // More pixels per voxel allowed: coarser still.
  const ViewNeeds loose = viewNeeds(p, frameOf(Camera{}, extent, 1024), extent, 8.0, false, 100000);
  EXPECT_GT(std::accumulate(loose.wanted.begin(), loose.wanted.end(), 0),
            std::accumulate(big.wanted.begin(), big.wanted.end(), 0));
  // Zoomed in: bricks out of the view are not needed.
  const PagedLayout fine = PagedLayout::plan({{256, 256, 256}, {128, 128, 128}}, 32);
  Camera close;
  close.zoom = 6.0;
  const glm::dvec3 e256(256.0);
  const ViewNeeds zoomed = viewNeeds(fine, frameOf(close, e256, 64), e256, 1.0, true, 100000);
  EXPECT_EQ(viewNeeds(fine, frameOf(Camera{}, e256, 64), e256, 1.0, true, 100000).bricks.size(),
            512u);
  EXPECT_LT(zoomed.bricks.size(), 400u);
  EXPECT_GT(zoomed.bricks.size(), 0u);
}

TEST(PagedLayout, ABudgetTooSmallCoarsensTheFarthestFirst) {
  const PagedLayout p = PagedLayout::plan({{128, 128, 128}, {64, 64, 64}, {32, 32, 32}}, 32);
  const glm::dvec3 extent(128.0);
  const CameraFrame f = frameOf(Camera{}, extent, 256);
  const ViewNeeds n = viewNeeds(p, f, extent, 1.0, true, 20);
  EXPECT_TRUE(n.coarsened);
  EXPECT_LE(n.bricks.size(), 20u);
  // The nearest level-0 brick (the corner toward the eye) kept the finest level.
  std::size_t nearest = 0;
  double best = 1e300;
  const PagedLevel& l0 = p.levels[0];
  for (std::size_t i = 0; i < n.wanted.size(); ++i) {
    const int x = static_cast<int>(i) % l0.grid[0];
    const int y = static_cast<int>(i) / l0.grid[0] % l0.grid[1];
    const int z = static_cast<int>(i) / (l0.grid[0] * l0.grid[1]);
    const glm::dvec3 c = (glm::dvec3(x, y, z) + 0.5) / 4.0 * extent - extent * 0.5;
    const double d = glm::length(c - f.eye);
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  EXPECT_EQ(n.wanted[nearest], *std::min_element(n.wanted.begin(), n.wanted.end()));
}

/// A volume whose every voxel says where it is, as a store with small chunks.
Volume addressVolume() {
  Volume v;
  v.dims = {37, 21, 12};
  v.type = VoxelType::UInt16;
  v.source = "address";
  v.data.resize(v.byteSize());
  std::size_t i = 0;
  for (int z = 0; z < v.dims[2]; ++z) {
    for (int y = 0; y < v.dims[1]; ++y) {
      for (int x = 0; x < v.dims[0]; ++x, ++i) {
        const auto value = static_cast<std::uint16_t>(x + 40 * y + 1000 * z);
        std::memcpy(v.data.data() + i * 2, &value, 2);
      }
    }
  }
  v.updateRange();
  return v;
}

TEST(BrickStream, BricksCrossChunksWithTheirAprons) {
  const fs::path dir = test::scratchDir();
  const Volume v = addressVolume();
  zarr::WriteOptions o;
  o.chunk = 8;
  o.codec = zarr::WriteCodec::BloscLz4;
  zarr::writeOmeZarr(v, (dir / "a.ome.zarr").string(), o);
  const zarr::Store store = zarr::openStore(dir / "a.ome.zarr");
  std::vector<std::array<int, 3>> dims;
  for (const auto& l : store.levels) {
    dims.push_back(l.dims);
  }
  const PagedLayout layout = PagedLayout::plan(dims, 16);
  BrickStream stream(store, layout, std::size_t{1} << 20);
  // Brick (1, 1, 0) of level 0: voxels 16..32, 16..20, 0..11: chunks on both sides of each edge.
  const LoadedBrick b = stream.load({0, {1, 1, 0}});
  ASSERT_EQ(b.size, (std::array<int, 3>{17, 5, 12}));
  int bad = 0;
  for (int z = 0; z < b.size[2]; ++z) {
    for (int y = 0; y < b.size[1]; ++y) {
      for (int x = 0; x < b.size[0]; ++x) {
        std::uint16_t got = 0;
        std::memcpy(&got, b.voxels.data() + ((z * b.size[1] + y) * b.size[0] + x) * 2, 2);
        bad += got == v.stored(16 + x, 16 + y, z) ? 0 : 1;
      }
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_DOUBLE_EQ(b.lo, v.stored(16, 16, 0));
  EXPECT_DOUBLE_EQ(b.hi, v.stored(32, 20, 11));
  // A coarser level's brick is that level's voxels (the pyramid's means).
  const Volume level1 = zarr::readLevel(store, 1);
  const LoadedBrick c = stream.load({1, {1, 0, 0}});
  std::uint16_t first = 0;
  std::memcpy(&first, c.voxels.data(), 2);
  EXPECT_DOUBLE_EQ(first, level1.stored(16, 0, 0));
}

TEST(BrickStream, TheReadersBringWhatIsAskedAndTheCacheKeepsItsBudget) {
  const fs::path dir = test::scratchDir();
  zarr::WriteOptions o;
  o.chunk = 8;
  zarr::writeOmeZarr(addressVolume(), (dir / "a.ome.zarr").string(), o);
  const zarr::Store store = zarr::openStore(dir / "a.ome.zarr");
  std::vector<std::array<int, 3>> dims;
  for (const auto& l : store.levels) {
    dims.push_back(l.dims);
  }
  const PagedLayout layout = PagedLayout::plan(dims, 8);
  const std::size_t budget = 4 * 8 * 8 * 8 * 2;  // four chunks
  BrickStream stream(store, layout, budget, 0, 2);
  std::vector<BrickKey> keys;
  for (int z = 0; z < layout.levels[0].grid[2]; ++z) {
    for (int y = 0; y < layout.levels[0].grid[1]; ++y) {
      for (int x = 0; x < layout.levels[0].grid[0]; ++x) {
        keys.push_back({0, {x, y, z}});
      }
    }
  }
  stream.request(keys);
  std::set<BrickKey> got;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (got.size() < keys.size() && std::chrono::steady_clock::now() < until) {
    stream.waitForReady(100);
    for (const LoadedBrick& b : stream.takeReady()) {
      got.insert(b.key);
    }
  }
  EXPECT_EQ(got.size(), keys.size());
  const BrickStreamStats s = stream.stats();
  EXPECT_LE(s.hostPeak, budget);
  EXPECT_GT(s.chunkHits, 0u);  // neighbours' aprons come from chunks already decoded
  EXPECT_GT(s.bytesRead, 0u);
  EXPECT_FALSE(stream.busy());
}

}  // namespace
}  // namespace tfs
