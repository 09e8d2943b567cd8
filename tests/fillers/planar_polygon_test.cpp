// A box side's piece of a fault band cut into triangles for TetGen: every corner kept (collinear
// border points too), the polygon's area and orientation kept, no sliver from a flat corner.
#include "planar_polygon.hpp"

#include <gtest/gtest.h>
#include <refusal.hpp>

#include <cmath>
#include <set>

namespace basinmesh::filling {
namespace {

// A polygon in the vertical plane y = 5817 (modelA5's north side), given by its (x, z) corners.
VolumeMesh north_side(const std::vector<std::array<double, 2>>& xz) {
  VolumeMesh mesh;
  for (const auto& [x, z] : xz) mesh.add_point({x, 5817.0, z});
  return mesh;
}

std::vector<std::int64_t> all(const VolumeMesh& mesh) {
  std::vector<std::int64_t> ids(mesh.point_count());
  for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = static_cast<std::int64_t>(k);
  return ids;
}

// Twice the signed area in (x, z), positive counter-clockwise seen from -y (as (z, x) is seen).
double twice_area(const VolumeMesh& mesh, std::int64_t a, std::int64_t b, std::int64_t c) {
  const Vec3 p = mesh.point(a), q = mesh.point(b), r = mesh.point(c);
  return (q[2] - p[2]) * (r[0] - p[0]) - (q[0] - p[0]) * (r[2] - p[2]);
}

// A band's piece in the last layer: a short upper trace, the fault's trace down to the bottom,
// and eleven collinear points along the flat bottom.
std::vector<std::array<double, 2>> band_piece() {
  std::vector<std::array<double, 2>> xz{{2814.6, 938.3}, {2978.3, 930.5}, {3087.1, 924.4}, {3156.5, 806.6}};
  for (int k = 0; k <= 10; ++k) xz.push_back({4716.4 - 162.4 * k, -1837.6});
  return xz;
}

TEST(PlanarPolygon, EveryCornerKeptAndTheAreaWithTheOrientation) {
  const VolumeMesh mesh = north_side(band_piece());
  const auto polygon = all(mesh);
  const auto triangles = triangulate_planar(polygon, mesh);
  ASSERT_EQ(triangles.size(), polygon.size() - 2);
  double whole = 0;
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
    whole += twice_area(mesh, polygon[0], polygon[k], polygon[k + 1]);
  double sum = 0;
  std::set<std::int64_t> used;
  for (const auto& t : triangles) {
    const double a = twice_area(mesh, t[0], t[1], t[2]);
    EXPECT_GT(a * whole, 0) << "a triangle turned over or flat";
    sum += a;
    used.insert(t.begin(), t.end());
  }
  EXPECT_NEAR(sum, whole, 1e-9 * std::abs(whole));
  EXPECT_EQ(used.size(), polygon.size());
}

TEST(PlanarPolygon, AFlatCornerIsNoEarTip) {
  // The middle of three border points a millimetre off their chord (modelA5 at 200 x 200): cut
  // off as an ear it would be a sliver whose tip lies on the next triangle's edge.
  const VolumeMesh mesh = north_side({{0, 0}, {80, 0.001}, {160, 0}, {160, -2000}, {0, -2000}});
  for (const auto& t : triangulate_planar(all(mesh), mesh)) {
    const bool sliver = std::set<std::int64_t>(t.begin(), t.end()) == std::set<std::int64_t>{0, 1, 2};
    EXPECT_FALSE(sliver);
  }
}

TEST(PlanarPolygon, APolygonWithNoEarIsRefused) {
  // A bow tie: its two halves turn opposite ways, its area is nil, and no corner is an ear.
  const VolumeMesh mesh = north_side({{0, 0}, {100, -100}, {100, 0}, {0, -100}});
  EXPECT_EQ(test::refusal_of([&] { triangulate_planar(all(mesh), mesh); }),
            "a fault band's polygon on a box side is not simple");
}

}  // namespace
}  // namespace basinmesh::filling
