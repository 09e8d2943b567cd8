// emit_cells' steps on hand-made input: a fault wall's rungs sorted from the top down (and refused
// where two cross), and a fault face's piece between two pillars zipped into triangles.
#include "fault_conformity.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace basinmesh::assembly {
namespace {

TEST(FaultConformitySteps, SortRungsFromTheTopDown) {
  // Point id -> z: rungs (0, 1) at z 0 / -1, (2, 3) at -2 / -3, (4, 5) at -2 / -2.5.
  const std::vector<double> z{0, -1, -2, -3, -2, -2.5};
  std::vector<Rung> list{{2, 3}, {0, 1}, {4, 5}};
  sort_rungs(list, [&](std::int64_t id) { return z[static_cast<std::size_t>(id)]; });
  EXPECT_EQ(list, (std::vector<Rung>{{0, 1}, {4, 5}, {2, 3}}));
}

TEST(FaultConformitySteps, SortRungsRefusesRungsThatCross) {
  // (0, 1) from z 0 down to -3 and (2, 3) from -1 up to -2: they cross between the wall's nodes.
  const std::vector<double> z{0, -3, -1, -2};
  std::vector<Rung> list{{0, 1}, {2, 3}};
  try {
    sort_rungs(list, [&](std::int64_t id) { return z[static_cast<std::size_t>(id)]; });
    FAIL() << "crossing rungs accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "two horizon lips cross on a fault between two grid nodes: one at z 0 then -3, the other at z -1 "
                 "then -2 (the throw changes by more than a layer there); not supported yet");
  }
}

TEST(FaultConformitySteps, ZipPillarsCoversThePieceOnce) {
  // Left pillar points 0 (z 0), 1 (-1), 2 (-3); right pillar 3 (0), 4 (-2), 5 (-3): a piece with
  // four points on its sides zipped into four triangles, the higher next point first.
  const std::vector<double> z{0, -1, -3, 0, -2, -3};
  auto higher = [&](std::int64_t a, std::int64_t b) {
    const double za = z[static_cast<std::size_t>(a)], zb = z[static_cast<std::size_t>(b)];
    return za != zb ? za > zb : a < b;
  };
  const auto triangles = zip_pillars({2, 0, 1}, {5, 3, 4}, higher);
  const std::vector<std::array<std::int64_t, 3>> expected{{1, 3, 0}, {1, 4, 3}, {2, 4, 1}, {2, 5, 4}};
  EXPECT_EQ(triangles, expected);
  // A pillar with one point: a fan from it.
  EXPECT_EQ(zip_pillars({0}, {3, 4, 5}, higher), (std::vector<std::array<std::int64_t, 3>>{{0, 4, 3}, {0, 5, 4}}));
}

}  // namespace
}  // namespace basinmesh::assembly
