// The insertion order: the bit-parallel Hilbert index against the textbook loop, the curve's own
// properties, and an order that is a permutation, the same on every run.
#include "spatial_sort.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>

namespace basinmesh::delaunay {
namespace {

// The loop over the bits, rotating the quadrant at each level (Wikipedia's xy2d on a 2^16 grid).
std::uint32_t hilbert_by_loop(std::uint32_t x, std::uint32_t y) {
  std::uint32_t d = 0;
  for (std::uint32_t s = 1U << 15; s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) != 0 ? 1 : 0, ry = (y & s) != 0 ? 1 : 0;
    d += s * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = 0xFFFF - x;
        y = 0xFFFF - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

TEST(SpatialSort, HilbertIndexAgreesWithTheLoop) {
  std::mt19937 random(1);
  std::uniform_int_distribution<std::uint32_t> cell(0, 0xFFFF);
  for (int k = 0; k < 200000; ++k) {
    const auto x = cell(random), y = cell(random);
    ASSERT_EQ(hilbert_index(x, y), hilbert_by_loop(x, y)) << x << ' ' << y;
  }
  EXPECT_EQ(hilbert_index(0xFFFF, 0), 0xFFFFFFFFU);  // the curve ends in the other bottom corner
}

TEST(SpatialSort, TheCurveFillsTheSquareFromTheOriginInAdjacentSteps) {
  // The first 4^8 indices fill the 256 x 256 cells at the origin, each beside the one before.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> at(1 << 16);
  std::vector<bool> seen(1 << 16, false);
  for (std::uint32_t x = 0; x < 256; ++x)
    for (std::uint32_t y = 0; y < 256; ++y) {
      const auto d = hilbert_index(x, y);
      ASSERT_LT(d, 1U << 16);
      ASSERT_FALSE(seen[d]);
      seen[d] = true;
      at[d] = {x, y};
    }
  for (std::size_t d = 1; d < at.size(); ++d) {
    const auto dx = static_cast<int>(at[d].first) - static_cast<int>(at[d - 1].first);
    const auto dy = static_cast<int>(at[d].second) - static_cast<int>(at[d - 1].second);
    ASSERT_EQ(std::abs(dx) + std::abs(dy), 1) << "step " << d;
  }
}

TEST(SpatialSort, TheOrderIsAPermutationAndTheSameEveryRun) {
  std::mt19937_64 random(4);
  std::uniform_real_distribution<double> u(-5, 5);
  std::vector<Vec2> points(100000);
  for (auto& p : points) p = {u(random), u(random)};
  points[7] = points[3];  // duplicates and a point on the bounding box are fine
  const auto order = insertion_order(points);
  EXPECT_EQ(order, insertion_order(points));
  std::vector<std::int32_t> sorted(order.begin(), order.end());
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], static_cast<std::int32_t>(i));
  EXPECT_EQ(insertion_order(std::vector<Vec2>(1, Vec2{1, 1})).size(), 1U);  // a zero extent
}

}  // namespace
}  // namespace basinmesh::delaunay
