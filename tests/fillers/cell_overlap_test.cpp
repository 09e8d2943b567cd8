// Cells that share a face on one side of it overlap: refused, with the types and the place.
#include "cell_overlap.hpp"

#include <gtest/gtest.h>
#include <refusal.hpp>

namespace basinmesh::filling {
namespace {

// Two tetrahedra on the triangle (0, 1, 2) at z = 0: apexes 3 (above) and 4 (above or below).
VolumeMesh two_tetrahedra(double second_apex_z) {
  VolumeMesh mesh;
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0.2, 0.2, 1}, Vec3{0.3, 0.3, second_apex_z}})
    mesh.add_point(p);
  // VTK tetra: positive when the apex sees (0, 1, 2) counter-clockwise.
  mesh.add_cell(CellType::tetra, {0, 1, 2, 3});
  if (second_apex_z < 0)
    mesh.add_cell(CellType::tetra, {0, 2, 1, 4});
  else
    mesh.add_cell(CellType::tetra, {0, 1, 2, 4});
  return mesh;
}

TEST(CellOverlap, CellsOnTheTwoSidesOfTheirFacePass) {
  EXPECT_EQ(test::refusal_of([] { check_cells_do_not_overlap(two_tetrahedra(-1)); }), "");
}

TEST(CellOverlap, CellsOnOneSideOfTheirFaceAreRefused) {
  EXPECT_EQ(test::refusal_of([] { check_cells_do_not_overlap(two_tetrahedra(0.5)); }),
            "a tetra and a tetra overlap: both lie on one side of the face they share, at (0, 0, 0); nothing was "
            "written");
}

}  // namespace
}  // namespace basinmesh::filling
