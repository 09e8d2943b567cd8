// assemblers.columns' apex for a cell cut from one point: the deepest point of the cell's kernel.
#include "cell_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace basinmesh::assembly {
namespace {

// The corner tetrahedron x, y, z > 0, x + y + z < 1: its deepest point is its incentre.
std::vector<HalfSpace> corner_tetrahedron() {
  const Vec3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  return {inner_side(o, x, y), inner_side(o, z, x), inner_side(o, y, z), inner_side(x, z, y)};
}

TEST(CellKernel, InnerSideIsWhereTheRightHandedEdgesPoint) {
  const HalfSpace h = inner_side({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  EXPECT_DOUBLE_EQ(h.normal[2], 1.0);
  EXPECT_DOUBLE_EQ(h.offset, 0.0);
}

TEST(CellKernel, DeepestPointOfATetrahedronIsItsIncentre) {
  const double r = 1 / (3 + std::sqrt(3.0));
  // From inside, and from a start outside the kernel (as a sheared cell's centre is).
  for (const Vec3 start : {Vec3{0.1, 0.1, 0.1}, Vec3{5, -3, 2}}) {
    const Vec3 p = deepest_point(corner_tetrahedron(), start, 1.0);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(p[d], r, 1e-3) << d;
  }
}

TEST(CellKernel, DeepestPointIsFoundAtTheCellsScale) {
  // The same tetrahedron 2 km across, 1 km up: the answer scales with it.
  auto sides = corner_tetrahedron();
  for (auto& s : sides) s.offset = 2000 * s.offset + 1000 * s.normal[2];
  const double r = 2000 / (3 + std::sqrt(3.0));
  const Vec3 p = deepest_point(sides, {300, 300, 1300}, 2000);
  EXPECT_NEAR(p[0], r, 1.0);
  EXPECT_NEAR(p[1], r, 1.0);
  EXPECT_NEAR(p[2], 1000 + r, 1.0);
}

}  // namespace
}  // namespace basinmesh::assembly
