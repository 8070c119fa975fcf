// Empty-space skipping's leaps: each empty block's distance to the nearest occupied one in the
// chessboard metric (capped), so that the cube a ray leaves at once holds no occupied block.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <random>

#include "renderer/render/empty_space.h"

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

}  // namespace
}  // namespace tfs
