// Node copies around fault walls (node_copy) and the cell geometry every stage shares.
#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/data/grid_stack.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace basinmesh {
namespace {

GridStack grid(std::uint32_t ni, std::uint32_t nj) {
  GridStack g;
  g.ni = ni;
  g.nj = nj;
  g.horizons.resize(1);
  g.horizons[0].edge_fault.assign(g.nodes_per_horizon(), {-1, -1, -1, -1});
  return g;
}

TEST(NodeCopies, AnInteriorNodeWithoutWallsHasOneCopy) {
  const auto g = grid(3, 3);
  EXPECT_EQ(node_copy_count(g, g.horizons[0], 1, 1), 1);
  for (int s = 0; s < 8; ++s) EXPECT_EQ(node_copy(g, g.horizons[0], 1, 1, s), 0);
}

TEST(NodeCopies, AStraightWallSplitsTheNodesOnIt) {
  auto g = grid(3, 3);
  // A fault along j = 1: edges (0,1)-(1,1)-(2,1).
  g.horizons[0].edge_fault[g.node(0, 1)][kEast] = 0;
  g.horizons[0].edge_fault[g.node(1, 1)][kEast] = 0;
  const auto& h = g.horizons[0];
  EXPECT_EQ(node_copy_count(g, h, 1, 1), 2);
  EXPECT_EQ(node_copy_count(g, h, 0, 1), 2);  // a border node the wall reaches
  EXPECT_EQ(node_copy_count(g, h, 1, 0), 1);
  // Above the wall (sectors 0-3) one copy, below (4-7) the other.
  EXPECT_EQ(node_copy(g, h, 1, 1, 0), node_copy(g, h, 1, 1, 3));
  EXPECT_EQ(node_copy(g, h, 1, 1, 4), node_copy(g, h, 1, 1, 7));
  EXPECT_NE(node_copy(g, h, 1, 1, 0), node_copy(g, h, 1, 1, 4));
}

TEST(NodeCopies, AWallEndingAtANodeLeavesItWhole) {
  auto g = grid(3, 3);
  g.horizons[0].edge_fault[g.node(0, 1)][kEast] = 0;  // from the border to (1,1): the tip
  EXPECT_EQ(node_copy_count(g, g.horizons[0], 1, 1), 1);
}

TEST(NodeCopies, ADiagonalWallSeparatesTheTwoHalvesOfItsQuad) {
  auto g = grid(3, 3);
  g.horizons[0].edge_fault[g.node(0, 0)][kDiagonal] = 0;  // (0,0)-(1,1)
  g.horizons[0].edge_fault[g.node(1, 1)][kDiagonal] = 0;  // (1,1)-(2,2)
  const auto& h = g.horizons[0];
  ASSERT_EQ(node_copy_count(g, h, 1, 1), 2);
  // Below the line y = x: sectors 0 (E-NE) and 5-7; above: 1-4.
  for (const int s : {5, 6, 7}) EXPECT_EQ(node_copy(g, h, 1, 1, 0), node_copy(g, h, 1, 1, s));
  for (const int s : {2, 3, 4}) EXPECT_EQ(node_copy(g, h, 1, 1, 1), node_copy(g, h, 1, 1, s));
  EXPECT_NE(node_copy(g, h, 1, 1, 0), node_copy(g, h, 1, 1, 1));
  EXPECT_THROW(static_cast<void>(node_copy(g, h, 0, 0, 4)), std::out_of_range);  // outside the grid
}

TEST(CellGeometry, UnitCellsScoreOneAndInvertedCellsScoreBelowZero) {
  const std::vector<Vec3> cube{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  EXPECT_DOUBLE_EQ(scaled_jacobian(CellType::hexahedron, cube), 1.0);
  EXPECT_NEAR(cell_volume(CellType::hexahedron, cube), 1.0, 1e-15);
  const std::vector<Vec3> upside_down{cube[4], cube[5], cube[6], cube[7], cube[0], cube[1], cube[2], cube[3]};
  EXPECT_LT(scaled_jacobian(CellType::hexahedron, upside_down), 0.0);
  // VTK's wedge: triangle 0,1,2 clockwise seen from 3,4,5.
  const std::vector<Vec3> wedge{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 0, 1}};
  EXPECT_NEAR(scaled_jacobian(CellType::wedge, wedge), std::sqrt(0.5), 1e-15);  // the 45-degree corners
  EXPECT_NEAR(cell_volume(CellType::wedge, wedge), 0.5, 1e-15);
  const std::vector<Vec3> tetra{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_GT(scaled_jacobian(CellType::tetra, tetra), 0.0);
  EXPECT_NEAR(cell_volume(CellType::tetra, tetra), 1.0 / 6, 1e-15);
  const std::vector<Vec3> pyramid{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  EXPECT_GT(scaled_jacobian(CellType::pyramid, pyramid), 0.0);
  EXPECT_NEAR(cell_volume(CellType::pyramid, pyramid), 1.0 / 3, 1e-15);
  // A sheared hexahedron keeps its volume (the trilinear map's).
  auto sheared = cube;
  for (int k = 4; k < 8; ++k) sheared[static_cast<std::size_t>(k)][0] += 0.5;
  EXPECT_NEAR(cell_volume(CellType::hexahedron, sheared), 1.0, 1e-15);
}

}  // namespace
}  // namespace basinmesh
