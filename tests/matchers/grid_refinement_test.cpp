// matchers.nearest's local refinement: a column and a row inserted through one cell of every
// horizon's grid, on modelA5's unfolded horizons, and what it does for f3's junction with f1.
#include <coons_grid.hpp>
#include <gocad_reader.hpp>
#include <grid_refinement.hpp>
#include <harmonic_unfolding.hpp>
#include <matched_nodes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace basinmesh {
namespace {

namespace fs = std::filesystem;

fs::path model_a5() { return fs::path(BASINMESH_SHARED_DIR) / "data" / "ringmesh" / "modelA5.ml"; }

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double distance_to_border(const Polyline2& border, const Vec2& q) {
  double best = std::numeric_limits<double>::max();
  const auto& p = border.points;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec2& a = p[k];
    const Vec2& b = p[(k + 1) % p.size()];
    const Vec2 d{b[0] - a[0], b[1] - a[1]};
    const double t = std::clamp(((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]), 0.0, 1.0);
    best = std::min(best, std::hypot(q[0] - a[0] - t * d[0], q[1] - a[1] - t * d[1]));
  }
  return best;
}

std::shared_ptr<const UnfoldedModel> unfolded_a5() {
  const auto model = std::make_shared<const BasinModel>(gocad::read_gocad(model_a5()));
  return std::make_shared<const UnfoldedModel>(unfolding::unfold_harmonic(model, {}));
}

// Old nodes keep their places and flags; the new line's interior nodes are the middles of the
// edges they split, its two border nodes lie on the border; every quad stays convex.
TEST(GridRefinement, AColumnAndARowThroughOneCellOfEveryHorizon) {
  if (!fs::exists(model_a5())) GTEST_SKIP() << "needs ../shared/data: absent";
  const auto unfolded = unfolded_a5();
  const GridStack grids = gridding::coons_grids(unfolded, {20, 20});
  const GridStack refined = matching::insert_row(matching::insert_column(grids, 7), 3);
  ASSERT_EQ(refined.ni, 22U);
  ASSERT_EQ(refined.nj, 22U);
  ASSERT_EQ(refined.horizons.size(), grids.horizons.size());
  for (std::size_t h = 0; h < grids.horizons.size(); ++h) {
    SCOPED_TRACE(h);
    const HorizonGrid& g = grids.horizons[h];
    const HorizonGrid& r = refined.horizons[h];
    auto old_of = [](std::uint32_t k, std::uint32_t at) { return k > at + 1 ? k - 1 : k; };
    for (std::uint32_t j = 0; j < refined.nj; ++j)
      for (std::uint32_t i = 0; i < refined.ni; ++i) {
        const std::size_t n = refined.node(i, j);
        const bool border = i == 0 || j == 0 || i + 1 == refined.ni || j + 1 == refined.nj;
        EXPECT_EQ((r.flags[n] & kBorder) != 0, border) << i << "," << j;
        if (i != 8 && j != 4) {
          const std::size_t o = grids.node(old_of(i, 7), old_of(j, 3));
          EXPECT_EQ(r.uv[n], g.uv[o]);
          EXPECT_EQ(r.flags[n], g.flags[o]);
        } else if (border) {
          EXPECT_LT(distance_to_border(unfolded->horizons[h].border, r.uv[n]), 1e-9) << i << "," << j;
          EXPECT_FALSE(r.flags[n] & kCorner);
        } else if (i == 8 && j != 4) {  // the middle of the edge (7,j)-(8,j) of the grid before
          const Vec2& a = g.uv[grids.node(7, old_of(j, 3))];
          const Vec2& b = g.uv[grids.node(8, old_of(j, 3))];
          EXPECT_EQ(r.uv[n], (Vec2{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2}));
        }
      }
    for (std::uint32_t j = 0; j + 1 < refined.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < refined.ni; ++i) {
        const auto corner = [&](std::uint32_t ci, std::uint32_t cj) -> const Vec2& {
          return r.uv[refined.node(ci, cj)];
        };
        const Vec2 &a = corner(i, j), &b = corner(i + 1, j), &c = corner(i + 1, j + 1), &d = corner(i, j + 1);
        EXPECT_TRUE(cross(a, b, d) > 0 && cross(b, c, a) > 0 && cross(c, d, b) > 0 && cross(d, a, c) > 0)
            << i << "," << j;
      }
  }
  EXPECT_THROW(matching::insert_column(grids, 20), std::logic_error);  // no column 21 to insert before
}

TEST(GridRefinement, TheCellThatHoldsAPoint) {
  if (!fs::exists(model_a5())) GTEST_SKIP() << "needs ../shared/data: absent";
  const GridStack grids = gridding::coons_grids(unfolded_a5(), {20, 20});
  const HorizonGrid& g = grids.horizons[2];
  const Vec2& a = g.uv[grids.node(13, 5)];
  const Vec2& c = g.uv[grids.node(14, 6)];
  EXPECT_EQ(matching::cell_containing(grids, 2, {(a[0] + c[0]) / 2, (a[1] + c[1]) / 2}),
            (std::array<std::uint32_t, 2>{13, 5}));
}

// At 90 cells a side, no node of f1's chain on h2 can move onto f3's junction without folding a
// quad: without refinement f3's chain ends on the nearest f1 node where it stands, 1.7 grid steps
// back along f3's strike (the fault bands refuse that). One column and one row through the
// junction's cell, on every horizon, and a node reaches it.
TEST(GridRefinement, ModelA5JunctionAt90CellsNeedsOneColumnAndOneRow) {
  if (!fs::exists(model_a5())) GTEST_SKIP() << "needs ../shared/data: absent";
  const GridStack grids = gridding::coons_grids(unfolded_a5(), {90, 90});
  matching::MatchSettings settings;
  settings.shared = false;
  matching::MatchReport report;
  const GridStack matched = matching::match_fault_paths(grids, settings, report);
  EXPECT_EQ(report.refined, 2U);
  EXPECT_EQ(matched.ni, 92U);
  EXPECT_EQ(matched.nj, 92U);
  settings.max_refinements = 0;
  const GridStack unrefined = matching::match_fault_paths(grids, settings, report);
  EXPECT_EQ(report.refined, 0U);
  EXPECT_EQ(unrefined.ni, 91U);
}

}  // namespace
}  // namespace basinmesh
