// Brick layout (bricks.h): every brick gets its own slot inside an atlas that the GL can hold.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "renderer/core/error.h"
#include "renderer/render/bricks.h"

namespace tfs {
namespace {

const TextureFits kAnything = [](const std::array<int, 3>&) { return true; };

// Every brick lies inside its atlas and no two share a voxel.
void expectDisjointSlots(const BrickLayout& l, const std::array<int, 3>& dims) {
  std::set<std::tuple<int, int, int, int>> seen;
  for (int z = 0; z < l.grid[2]; ++z) {
    for (int y = 0; y < l.grid[1]; ++y) {
      for (int x = 0; x < l.grid[0]; ++x) {
        int atlas = -1;
        std::array<int, 3> o{};
        l.place({x, y, z}, atlas, o);
        ASSERT_GE(atlas, 0);
        ASSERT_LT(atlas, l.atlases);
        const auto size = l.atlasSize(atlas);
        const auto n = l.brickVoxels({x, y, z}, dims);
        for (std::size_t a = 0; a < 3; ++a) {
          EXPECT_EQ(o[a] % l.slot[a], 0);
          EXPECT_LE(o[a] + n[a], size[a]) << "brick " << x << "," << y << "," << z;
          EXPECT_GE(n[a], 1);
          EXPECT_LE(n[a], l.slot[a]);
        }
        EXPECT_TRUE(seen.insert({atlas, o[0], o[1], o[2]}).second) << "slot used twice";
      }
    }
  }
}

TEST(Bricks, AVolumeThatFitsStaysOneTexture) {
  const BrickLayout l = planBricks({64, 32, 16}, 2048, 0, kAnything, "v");
  EXPECT_FALSE(l.bricked);
  EXPECT_EQ(l.atlases, 1);
}

TEST(Bricks, ForcedBricksCoverEveryCellWithAnApron) {
  const std::array<int, 3> dims{25, 10, 1};
  const BrickLayout l = planBricks(dims, 2048, 7, kAnything, "v");
  ASSERT_TRUE(l.bricked);
  // 24 cells in bricks of 7: 4 bricks, the last of 3 cells (4 voxels with its apron).
  EXPECT_EQ(l.grid, (std::array<int, 3>{4, 2, 1}));
  EXPECT_EQ(l.slot, (std::array<int, 3>{8, 8, 1}));
  EXPECT_EQ(l.brickVoxels({3, 1, 0}, dims), (std::array<int, 3>{4, 3, 1}));
  expectDisjointSlots(l, dims);
}

TEST(Bricks, AWideVolumeFoldsIntoAnAtlasWithinTheTextureLimit) {
  const std::array<int, 3> dims{2304, 96, 96};
  const BrickLayout l = planBricks(dims, 2048, 0, kAnything, "wide");
  ASSERT_TRUE(l.bricked);
  EXPECT_EQ(l.brick, BrickLayout::kDefaultBrick);
  for (int a = 0; a < l.atlases; ++a) {
    for (int s : l.atlasSize(a)) {
      EXPECT_LE(s, 2048);
    }
  }
  expectDisjointSlots(l, dims);
}

TEST(Bricks, AnAtlasTheGlRefusesIsSplitIntoSeveral) {
  // A GL that holds at most 300^3 voxels per texture (llvmpipe caps one near 1 GiB).
  const TextureFits small = [](const std::array<int, 3>& n) {
    return static_cast<double>(n[0]) * n[1] * n[2] <= 300.0 * 300.0 * 300.0;
  };
  const std::array<int, 3> dims{600, 600, 300};
  const BrickLayout l = planBricks(dims, 2048, 100, small, "big");
  EXPECT_GT(l.atlases, 1);
  for (int a = 0; a < l.atlases; ++a) {
    EXPECT_TRUE(small(l.atlasSize(a)));
  }
  expectDisjointSlots(l, dims);
}

TEST(Bricks, MoreAtlasesThanTheShaderSamplesIsRefusedNamingTheFile) {
  const TextureFits tiny = [](const std::array<int, 3>& n) {
    return static_cast<double>(n[0]) * n[1] * n[2] <= 20.0 * 20.0 * 20.0;
  };
  try {
    planBricks({200, 200, 200}, 2048, 16, tiny, "huge.nrrd");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("huge.nrrd"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tfs
