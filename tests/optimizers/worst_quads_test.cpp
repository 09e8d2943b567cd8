// optimizers.orthogonality's lift of the worst quads (worst_quads.hpp) on a flat two-horizon stack
// whose top grid has one fixed node pulled off its place, as a matched fault node is: the worst
// quad rises, no quad ends below the start's worst, nothing folds, fixed nodes stay, the column
// cells stay above the floor, and the other horizon is left alone.
#include "worst_quads.hpp"
#include "horizon_plan.hpp"
#include "orthogonality_objective.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <gtest/gtest.h>

namespace basinmesh::optimization {
namespace {

constexpr std::uint32_t kN = 9;
constexpr double kH = 10;

// The plane z = height over the square the grid covers, as an unfolded horizon of two triangles.
UnfoldedHorizon plane(double height) {
  UnfoldedHorizon u;
  const double a = -kH, b = kN * kH;
  u.uv = {{a, a}, {b, a}, {b, b}, {a, b}};
  for (const auto& p : u.uv) u.xyz.push_back({p[0], p[1], height});
  u.triangles = {{0, 1, 2}, {0, 2, 3}};
  u.triangle_xyz = u.triangles;
  u.triangle_block = {0, 0};
  return u;
}

GridStack bent_stack() {
  GridStack grids;
  grids.ni = grids.nj = kN;
  auto unfolded = std::make_shared<UnfoldedModel>();
  for (const double z : {0.0, -40.0}) {
    unfolded->horizons.push_back(plane(z));
    HorizonGrid g;
    for (std::uint32_t j = 0; j < kN; ++j)
      for (std::uint32_t i = 0; i < kN; ++i) {
        g.uv.push_back({i * kH, j * kH});
        g.xyz.push_back({i * kH, j * kH, z});
        g.flags.push_back(i == 0 || j == 0 || i + 1 == kN || j + 1 == kN ? kBorder : 0);
      }
    g.edge_fault.assign(grids.nodes_per_horizon(), {-1, -1, -1, -1});
    g.block.assign(grids.nodes_per_horizon(), 0);
    grids.horizons.push_back(std::move(g));
  }
  grids.unfolded = unfolded;
  // The top's middle node 0.4 of an edge off along the diagonal, and fixed there.
  HorizonGrid& top = grids.horizons[0];
  const std::size_t middle = grids.node(4, 4);
  top.xyz[middle] = {4.4 * kH, 4.4 * kH, 0};
  top.uv[middle] = {4.4 * kH, 4.4 * kH};
  top.flags[middle] |= kFaultPath;
  return grids;
}

double worst(const GridStack& grids, const HorizonGrid& g) {
  double w = 1;
  for (std::uint32_t j = 0; j + 1 < kN; ++j)
    for (std::uint32_t i = 0; i + 1 < kN; ++i) w = std::min(w, quad_orthogonality(quad_corners(grids, g, i, j)));
  return w;
}

std::vector<std::vector<std::uint8_t>> movable(const GridStack& grids) {
  std::vector<std::vector<std::uint8_t>> out;
  for (const auto& g : grids.horizons) {
    out.emplace_back(grids.nodes_per_horizon());
    for (std::size_t v = 0; v < out.back().size(); ++v) out.back()[v] = !(g.flags[v] & (kBorder | kFaultPath));
  }
  return out;
}

TEST(LiftWorstQuads, RaisesTheWorstQuadAndKeepsTheRestAboveIt) {
  const GridStack start = bent_stack();
  GridStack grids = start;
  std::vector<std::unique_ptr<smoothing::HorizonPlan>> plans(2);
  LiftReport report;
  lift_worst_quads(grids, movable(grids), 0.5, plans, report);
  const double before = worst(start, start.horizons[0]);
  EXPECT_NEAR(report.worst_before, before, 1e-15);
  EXPECT_LT(before, 0.75);  // the bend is real: 0.4 h off makes a corner of about 112 degrees
  EXPECT_GT(report.worst_after, before + 0.05);
  EXPECT_NEAR(report.worst_after, worst(grids, grids.horizons[0]), 1e-15);
  EXPECT_GT(report.quads, 0U);
  EXPECT_GT(report.moves, 0U);
  for (std::uint32_t j = 0; j + 1 < kN; ++j)
    for (std::uint32_t i = 0; i + 1 < kN; ++i) {
      const auto p = quad_corners(grids, grids.horizons[0], i, j);
      for (int k = 0; k < 4; ++k) {  // convex in plan
        const Vec3 &o = p[k], &a = p[(k + 1) % 4], &b = p[(k + 3) % 4];
        EXPECT_GT((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]), 0) << i << "," << j;
      }
      const auto cell = column_cell(grids, 0, i, j);
      ASSERT_TRUE(cell);
      EXPECT_GE(scaled_jacobian(CellType::hexahedron, *cell), OrthogonalityObjective::kCellFloor);
    }
  for (std::size_t v = 0; v < grids.nodes_per_horizon(); ++v) {
    EXPECT_DOUBLE_EQ(grids.horizons[0].xyz[v][2], 0);  // landed on the plane
    if (start.horizons[0].flags[v] & (kBorder | kFaultPath)) {
      EXPECT_EQ(grids.horizons[0].xyz[v], start.horizons[0].xyz[v]);
    }
    EXPECT_EQ(grids.horizons[1].xyz[v], start.horizons[1].xyz[v]);  // no quad below the level there
  }
}

TEST(LiftWorstQuads, MovesNothingWhenNoCornerMayMove) {
  GridStack grids = bent_stack();
  const GridStack start = grids;
  std::vector<std::unique_ptr<smoothing::HorizonPlan>> plans(2);
  LiftReport report;
  auto none = movable(grids);
  for (auto& m : none) std::fill(m.begin(), m.end(), 0);
  lift_worst_quads(grids, none, 0.5, plans, report);
  EXPECT_EQ(report.moves, 0U);
  EXPECT_EQ(report.worst_after, report.worst_before);
  EXPECT_EQ(grids.horizons[0].xyz, start.horizons[0].xyz);
}

TEST(LiftWorstQuads, LeavesARectangularGridAlone) {
  GridStack grids = bent_stack();
  HorizonGrid& top = grids.horizons[0];
  top.xyz[grids.node(4, 4)] = {4 * kH, 4 * kH, 0};
  top.uv[grids.node(4, 4)] = {4 * kH, 4 * kH};
  const GridStack start = grids;
  std::vector<std::unique_ptr<smoothing::HorizonPlan>> plans(2);
  LiftReport report;
  lift_worst_quads(grids, movable(grids), 0.5, plans, report);
  EXPECT_EQ(report.quads, 0U);
  EXPECT_EQ(report.worst_after, 1);
  EXPECT_EQ(grids.horizons[0].xyz, start.horizons[0].xyz);
}

}  // namespace
}  // namespace basinmesh::optimization
