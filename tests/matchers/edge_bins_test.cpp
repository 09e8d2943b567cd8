// matchers.nearest's EdgeBins: for any box, the edges it gives hold every grid edge whose bounding box
// meets the box, in the grid's order, each once; on a warped grid and on paths across it.
#include "edge_bins.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace basinmesh::matching {
namespace {

GridStack warped(std::uint32_t ni, std::uint32_t nj, std::vector<Vec2>& uv) {
  GridStack grids;
  grids.ni = ni;
  grids.nj = nj;
  uv.clear();
  for (std::uint32_t j = 0; j < nj; ++j)
    for (std::uint32_t i = 0; i < ni; ++i) {
      const double x = i * 10.0, y = j * 7.0;
      uv.push_back({x + 3 * std::sin(y / 40), y + 2 * std::cos(x / 30)});
    }
  return grids;
}

// Every edge whose bounding box meets [x0, x1] x [y0, y1], by a scan of the whole grid.
std::vector<std::uint64_t> scan(const GridStack& grids, const std::vector<Vec2>& uv, double x0, double y0, double x1,
                                double y1) {
  std::vector<std::uint64_t> out;
  for (std::uint32_t j = 0; j < grids.nj; ++j)
    for (std::uint32_t i = 0; i < grids.ni; ++i)
      for (std::uint64_t d = 0; d < 2; ++d) {
        if (d == 0 ? i + 1 == grids.ni : j + 1 == grids.nj) continue;
        const std::size_t a = grids.node(i, j), b = d == 0 ? a + 1 : a + grids.ni;
        if (std::max(uv[a][0], uv[b][0]) < x0 || std::min(uv[a][0], uv[b][0]) > x1 ||
            std::max(uv[a][1], uv[b][1]) < y0 || std::min(uv[a][1], uv[b][1]) > y1)
          continue;
        out.push_back(2 * a + d);
      }
  return out;
}

TEST(EdgeBins, HoldEveryEdgeAScanFindsInTheGridsOrder) {
  std::vector<Vec2> uv;
  const GridStack grids = warped(61, 43, uv);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(-20, 620), y(-20, 310);
  for (int path = 0; path < 20; ++path) {
    std::vector<Vec2> points;
    for (int k = 0; k < 6; ++k) points.push_back({x(random), y(random)});
    const EdgeBins bins(grids, uv, points);
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const double x0 = std::min(points[k][0], points[k + 1][0]), x1 = std::max(points[k][0], points[k + 1][0]);
      const double y0 = std::min(points[k][1], points[k + 1][1]), y1 = std::max(points[k][1], points[k + 1][1]);
      const auto near = bins.near(x0, y0, x1, y1);
      ASSERT_TRUE(std::is_sorted(near.begin(), near.end()));
      ASSERT_EQ(std::adjacent_find(near.begin(), near.end()), near.end());
      const auto wanted = scan(grids, uv, x0, y0, x1, y1);
      ASSERT_TRUE(std::includes(near.begin(), near.end(), wanted.begin(), wanted.end())) << "path " << path;
      EXPECT_LT(near.size(), wanted.size() + 400u) << "the bins should narrow the search";
    }
  }
}

TEST(EdgeBins, APointLikePathStillFindsTheEdgesAroundIt) {
  std::vector<Vec2> uv;
  const GridStack grids = warped(11, 11, uv);
  const Vec2 p = uv[grids.node(4, 5)];  // on a node: its four edges meet it
  const std::vector<Vec2> points{p, p};
  const EdgeBins bins(grids, uv, points);
  const auto wanted = scan(grids, uv, p[0], p[1], p[0], p[1]);
  const auto near = bins.near(p[0], p[1], p[0], p[1]);
  EXPECT_EQ(wanted.size(), 4u);
  EXPECT_TRUE(std::includes(near.begin(), near.end(), wanted.begin(), wanted.end()));
}

}  // namespace
}  // namespace basinmesh::matching
