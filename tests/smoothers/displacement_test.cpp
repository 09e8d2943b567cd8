// smoothers.displacement's extension: exact for linear displacements (any lambda), second-order for a
// smooth solution of the homogeneous system, lambda resisting compression, and what is refused.
#include "boundary_mesh.hpp"
#include "displacement_extension.hpp"
#include "square_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace basinmesh::smoothing {
namespace {

// The unit square meshed from its boundary (per_side points per side); `fixed` flags the border.
TriangleMesh2D square(int per_side, std::vector<std::uint8_t>& fixed) {
  const TriangleMesh2D graph = test::square_graph(per_side);
  delaunay::BoundaryMeshReport report;
  auto mesh = delaunay::mesh_from_boundary(graph, delaunay::Region::parity, {}, report);
  fixed.assign(mesh.point_count(), 0);
  for (std::size_t i = 0; i < mesh.point_count(); ++i) {
    const auto p = mesh.point(i);
    fixed[i] = p[0] == 0 || p[0] == 1 || p[1] == 0 || p[1] == 1 ? 1 : 0;
  }
  return mesh;
}

template <class Field>
std::vector<double> on_border(const TriangleMesh2D& mesh, const std::vector<std::uint8_t>& fixed, Field field) {
  std::vector<double> v(2 * mesh.point_count(), 0);
  for (std::size_t i = 0; i < mesh.point_count(); ++i)
    if (fixed[i] != 0) {
      const auto d = field(mesh.point(i)[0], mesh.point(i)[1]);
      v[2 * i] = d[0];
      v[2 * i + 1] = d[1];
    }
  return v;
}

TEST(DisplacementExtension, ALinearDisplacementIsExactWhateverLambda) {
  std::vector<std::uint8_t> fixed;
  const auto mesh = square(12, fixed);
  const auto linear = [](double x, double y) { return Vec2{0.1 * x - 0.05 * y + 0.02, 0.03 * x + 0.2 * y}; };
  for (double lambda : {0.0, 1.0, 100.0}) {
    DisplacementReport report;
    const auto v = extend_displacement(mesh, on_border(mesh, fixed, linear), fixed, lambda, report);
    EXPECT_EQ(report.fixed, 48U);
    for (std::size_t i = 0; i < mesh.point_count(); ++i) {
      const auto d = linear(mesh.point(i)[0], mesh.point(i)[1]);
      EXPECT_NEAR(v[2 * i], d[0], 1e-12);
      EXPECT_NEAR(v[2 * i + 1], d[1], 1e-12);
    }
    EXPECT_GT(report.min_area_ratio, 0.5);
  }
}

TEST(DisplacementExtension, ConvergesAtSecondOrderToASmoothSolution) {
  // v = (x^2 - y^2, -2xy) / 10: harmonic and divergence-free, so it solves the system for every lambda.
  const auto exact = [](double x, double y) { return Vec2{(x * x - y * y) / 10, -2 * x * y / 10}; };
  double previous = 0;
  for (int per_side : {8, 16, 32}) {
    std::vector<std::uint8_t> fixed;
    const auto mesh = square(per_side, fixed);
    DisplacementReport report;
    const auto v = extend_displacement(mesh, on_border(mesh, fixed, exact), fixed, 5.0, report);
    double error = 0;
    for (std::size_t i = 0; i < mesh.point_count(); ++i) {
      const auto d = exact(mesh.point(i)[0], mesh.point(i)[1]);
      error = std::max({error, std::abs(v[2 * i] - d[0]), std::abs(v[2 * i + 1] - d[1])});
    }
    if (previous > 0) {
      EXPECT_GT(previous / error, 2.5) << per_side;  // about 4 for second order, on unstructured meshes
    }
    previous = error;
  }
  EXPECT_LT(previous, 2e-4);
}

TEST(DisplacementExtension, LambdaResistsCompression) {
  // The top side pushed down by a bump: with a larger lambda the interior keeps its area better.
  std::vector<std::uint8_t> fixed;
  const auto mesh = square(16, fixed);
  const auto push = [](double x, double y) { return Vec2{0, y == 1 ? -0.2 * std::sin(M_PI * x) : 0.0}; };
  const auto given = on_border(mesh, fixed, push);
  double previous = 0;
  for (double lambda : {0.0, 10.0}) {
    DisplacementReport report;
    const auto v = extend_displacement(mesh, given, fixed, lambda, report);
    // The integral of (div v)^2: its integral is the boundary's flux either way, but lambda spreads it.
    double divergence = 0;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const std::int32_t* p = &mesh.triangles[3 * t];
      const Vec2 a = mesh.point(p[0]), b = mesh.point(p[1]), c = mesh.point(p[2]);
      const double twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      const double gx[3] = {(b[1] - c[1]) / twice, (c[1] - a[1]) / twice, (a[1] - b[1]) / twice};
      const double gy[3] = {(c[0] - b[0]) / twice, (a[0] - c[0]) / twice, (b[0] - a[0]) / twice};
      double div = 0;
      for (int k = 0; k < 3; ++k) div += gx[k] * v[2 * p[k]] + gy[k] * v[2 * p[k] + 1];
      divergence += div * div * twice / 2;
    }
    if (lambda > 0) {
      EXPECT_LT(divergence, 0.8 * previous);
    }
    previous = divergence;
  }
}

TEST(DisplacementExtension, RefusesAMeshPartWithNothingHoldingIt) {
  std::vector<std::uint8_t> fixed;
  const auto mesh = square(6, fixed);
  std::vector<std::uint8_t> none(mesh.point_count(), 0);
  DisplacementReport report;
  try {
    (void)extend_displacement(mesh, std::vector<double>(2 * mesh.point_count(), 0), none, 1.0, report);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "point 0 is in a part of the mesh where no displacement is given: nothing holds it");
  }
  // A displacement that folds the mesh is reported by its area ratio.
  const auto fold = [](double x, double) { return Vec2{x == 1 ? -1.5 : 0.0, 0}; };
  const auto v = extend_displacement(mesh, on_border(mesh, fixed, fold), fixed, 0.0, report);
  EXPECT_LE(report.min_area_ratio, 0);
  EXPECT_GE(report.worst_triangle, 0);
  (void)v;
}

}  // namespace
}  // namespace basinmesh::smoothing
