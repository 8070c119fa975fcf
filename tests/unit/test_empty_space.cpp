// Empty-space skipping's leaps: each empty block's distance to the nearest occupied one in the
// chessboard metric (capped), so that the cube a ray leaves at once holds no occupied block; and
// the cache that keeps them while a TF edit leaves the same table entries visible.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>

#include "renderer/render/empty_space.h"
#include "renderer/tf/transfer_function.h"
#include "renderer/volume/synthetic.h"

namespace tfs {
namespace {

std::size_t index(const std::array<int, 3>& n, int x, int y, int z) {
  return (static_cast<std::size_t>(z) * static_cast<std::size_t>(n[1]) +
          static_cast<std::size_t>(y)) *
             static_cast<std::size_t>(n[0]) +
         static_cast<std::size_t>(x);
}

/// The leap by its definition: the largest d <= kMaxLeap whose cube of radius d - 1 is empty.
int bruteLeap(const std::vector<std::uint8_t>& occ, const std::array<int, 3>& n, int x, int y,
              int z) {
  int best = kMaxLeap + 1;
  for (int k = 0; k < n[2]; ++k) {
    for (int j = 0; j < n[1]; ++j) {
      for (int i = 0; i < n[0]; ++i) {
        if (occ[index(n, i, j, k)] != 0) {
          best = std::min(best, std::max({std::abs(i - x), std::abs(j - y), std::abs(k - z)}));
        }
      }
    }
  }
  return std::min(best, kMaxLeap);
}

TEST(EmptySpace, LeapsAreTheChessboardDistanceToTheNearestOccupiedBlock) {
  const std::array<int, 3> n{23, 17, 11};  // not cubes, not powers of two
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0);
  std::mt19937 rng(7);
  for (int i = 0; i < 6; ++i) {
    occ[index(n, static_cast<int>(rng() % 23), static_cast<int>(rng() % 17),
              static_cast<int>(rng() % 11))] = 1;
  }
  const std::vector<std::uint8_t> leaps = blockLeaps(occ, n);
  ASSERT_EQ(leaps.size(), occ.size());
  for (int z = 0; z < n[2]; ++z) {
    for (int y = 0; y < n[1]; ++y) {
      for (int x = 0; x < n[0]; ++x) {
        ASSERT_EQ(leaps[index(n, x, y, z)], bruteLeap(occ, n, x, y, z))
            << "block " << x << "," << y << "," << z;
      }
    }
  }
}

TEST(EmptySpace, AnEmptyGridLeapsTheMostAndAFullOneNot) {
  const std::array<int, 3> n{20, 20, 20};
  const std::vector<std::uint8_t> none(8000, 0);
  for (std::uint8_t d : blockLeaps(none, n)) {
    ASSERT_EQ(d, kMaxLeap) << "outside the grid counts as empty";
  }
  const std::vector<std::uint8_t> all(8000, 1);
  for (std::uint8_t d : blockLeaps(all, n)) {
    ASSERT_EQ(d, 0);
  }
}

/// A band of opacity over [lo, hi] of 0..255 data, in the colours given.
TransferFunction band(double lo, double hi, glm::dvec3 rgb) {
  TransferFunction tf = TransferFunction::defaultRamp(0.0, 255.0);
  tf.color = {{0.0, rgb}, {255.0, rgb}};
  tf.opacity = {{0.0, 0.0}, {lo, 0.0}, {0.5 * (lo + hi), 0.6}, {hi, 0.0}, {255.0, 0.0}};
  tf.markChanged();
  return tf;
}

BakedTable bakeOf(const TransferFunction& tf, double lo = 0.0, double hi = 255.0) {
  return tf.bake(1024, lo, hi, BakeSettings{}, lo, hi);
}

std::vector<std::uint8_t> fresh(const BlockRanges& r, const BakedTable& t) {
  return blockLeaps(blockOccupancy(r, t), r.blocks);
}

TEST(LeapCache, KeepsTheLeapsWhileTheSameEntriesStayVisible) {
  const Volume v = makeSynthetic("synthetic:marschner-lobb:48");
  const BlockRanges ranges = computeBlockRanges(v);
  ASSERT_NE(ranges.id, 0u);
  LeapCache cache;
  bool rebuilt = false;
  const BakedTable red = bakeOf(band(100.0, 140.0, {1.0, 0.0, 0.0}));
  EXPECT_EQ(*cache.leaps(ranges, red, &rebuilt), fresh(ranges, red));
  EXPECT_TRUE(rebuilt) << "the first call computes";
  // Some blocks leap and some are occupied: a test that a wrong set of leaps would fail.
  const std::vector<std::uint8_t> leaps = fresh(ranges, red);
  ASSERT_NE(std::count(leaps.begin(), leaps.end(), 0), 0);
  ASSERT_NE(std::count(leaps.begin(), leaps.end(), 0), static_cast<long>(leaps.size()));

  cache.leaps(ranges, red, &rebuilt);
  EXPECT_FALSE(rebuilt) << "the same table";
  // A colour edit: other RGB, the same entries with opacity > 0.
  const BakedTable blue = bakeOf(band(100.0, 140.0, {0.0, 0.2, 1.0}));
  EXPECT_EQ(*cache.leaps(ranges, blue, &rebuilt), fresh(ranges, blue));
  EXPECT_FALSE(rebuilt) << "a colour edit keeps the leaps";
}

TEST(LeapCache, RebuildsWhenTheVisibleEntriesTheDomainOrTheRangesChange) {
  const Volume v = makeSynthetic("synthetic:marschner-lobb:48");
  const BlockRanges ranges = computeBlockRanges(v);
  LeapCache cache;
  bool rebuilt = false;
  cache.leaps(ranges, bakeOf(band(100.0, 140.0, {1.0, 1.0, 1.0})));

  const BakedTable wider = bakeOf(band(60.0, 200.0, {1.0, 1.0, 1.0}));
  ASSERT_NE(fresh(ranges, wider), fresh(ranges, bakeOf(band(100.0, 140.0, {1.0, 1.0, 1.0}))))
      << "the edit must change the leaps for this test to mean anything";
  EXPECT_EQ(*cache.leaps(ranges, wider, &rebuilt), fresh(ranges, wider));
  EXPECT_TRUE(rebuilt) << "an opacity edit that shows other entries";

  const BakedTable shifted = bakeOf(band(60.0, 200.0, {1.0, 1.0, 1.0}), -50.0, 255.0);
  EXPECT_EQ(*cache.leaps(ranges, shifted, &rebuilt), fresh(ranges, shifted));
  EXPECT_TRUE(rebuilt) << "another domain";

  const BlockRanges again = computeBlockRanges(v);
  EXPECT_NE(again.id, ranges.id) << "each computation is its own";
  cache.leaps(again, shifted, &rebuilt);
  EXPECT_TRUE(rebuilt) << "other ranges";

  BlockRanges byHand = again;
  byHand.id = 0;
  cache.leaps(byHand, shifted, &rebuilt);
  EXPECT_TRUE(rebuilt);
  cache.leaps(byHand, shifted, &rebuilt);
  EXPECT_TRUE(rebuilt) << "ranges without an id are never trusted";

  cache.leaps(again, shifted);
  cache.clear();
  cache.leaps(again, shifted, &rebuilt);
  EXPECT_TRUE(rebuilt) << "after clear()";
}

TEST(LeapCache, AHolderKeepsItsLeapsWhenTheCacheRebuilds) {
  // The ray probe holds the leaps of one probe while another on the same thread may rebuild.
  const Volume v = makeSynthetic("synthetic:marschner-lobb:48");
  const BlockRanges ranges = computeBlockRanges(v);
  LeapCache cache;
  const BakedTable narrow = bakeOf(band(100.0, 140.0, {1.0, 1.0, 1.0}));
  const BakedTable wider = bakeOf(band(60.0, 200.0, {1.0, 1.0, 1.0}));
  ASSERT_NE(fresh(ranges, narrow), fresh(ranges, wider));
  const LeapCache::Leaps held = cache.leaps(ranges, narrow);
  bool rebuilt = false;
  EXPECT_EQ(*cache.leaps(ranges, wider, &rebuilt), fresh(ranges, wider));
  ASSERT_TRUE(rebuilt);
  EXPECT_EQ(*held, fresh(ranges, narrow)) << "the first result, unchanged by the rebuild";
}

}  // namespace
}  // namespace tfs
