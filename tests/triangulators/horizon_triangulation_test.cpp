// triangulators.horizon on a planar grid horizon: the polygons become holes (by the even-odd rule, each
// on its own), crossing polygons are cut where they cross, the surface keeps the horizon's heights.
#include "horizon_triangulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace basinmesh::delaunay {
namespace {

// A 41 x 41 grid of unit spacing on the plane z = 100 + x + 2 y, triangulated like a surface grid.
void plane_grid(Surface& surface) {
  surface.name = "plane";
  std::vector<OpenMesh::VertexHandle> v;
  for (int j = 0; j <= 40; ++j)
    for (int i = 0; i <= 40; ++i) v.push_back(surface.mesh.add_vertex({1.0 * i, 1.0 * j, 100.0 + i + 2.0 * j}));
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      const auto a = v[41 * j + i], b = v[41 * j + i + 1], c = v[41 * (j + 1) + i + 1], d = v[41 * (j + 1) + i];
      surface.mesh.add_face(a, b, c);
      surface.mesh.add_face(a, c, d);
    }
}

Polyline3 ring(std::vector<Vec2> corners, bool repeat_first) {
  Polyline3 line;
  for (const auto& c : corners) line.points.push_back({c[0], c[1], 0});
  if (repeat_first)
    line.points.push_back(line.points.front());
  else
    line.closed = true;
  return line;
}

double plan_area(const TriMesh& mesh) {
  double area = 0;
  for (const auto f : mesh.faces()) {
    auto it = mesh.cfv_iter(f);
    const auto a = mesh.point(*it++), b = mesh.point(*it++), c = mesh.point(*it);
    area += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
  }
  return area;
}

TEST(HorizonTriangulation, PolygonsBecomeHolesAndTheSurfaceKeepsItsHeights) {
  Surface horizon;
  plane_grid(horizon);
  PolylineSet polygons;
  polygons.lines.push_back(ring({{5.5, 5.5}, {12.5, 5.5}, {12.5, 9.5}, {5.5, 9.5}}, true));  // 7 x 4, ends at start
  polygons.lines.push_back(ring({{20.3, 20.3}, {30.3, 20.3}, {30.3, 24.3}, {20.3, 24.3}}, false));  // 10 x 4
  polygons.lines.push_back(
      ring({{25.3, 15.3}, {29.3, 15.3}, {29.3, 35.3}, {25.3, 35.3}}, false));  // crosses it: 4 x 20
  Polyline3 open;
  open.points = {{1, 30, 0}, {3, 31, 0}};
  polygons.lines.push_back(open);
  HorizonTriangulationReport report;
  triangulate_horizon(horizon, polygons, 0.5, report);
  EXPECT_EQ(report.polygons, 3U);
  EXPECT_EQ(report.skipped_open, 1U);
  EXPECT_EQ(report.triangulation.insertion.crossings, 4U);  // the two rectangles cross four times
  // The union of the holes: 28 + 40 + 80 - 4 x 4 of overlap.
  EXPECT_NEAR(plan_area(horizon.mesh), 1600.0 - (28 + 40 + 80 - 16), 1e-9);
  for (const auto v : horizon.mesh.vertices()) {
    const auto p = horizon.mesh.point(v);
    EXPECT_NEAR(p[2], 100 + p[0] + 2 * p[1], 1e-9) << p[0] << ' ' << p[1];
  }
  for (const auto f : horizon.mesh.faces()) {
    Vec2 g{0, 0};
    for (const auto v : horizon.mesh.fv_range(f)) {
      g[0] += horizon.mesh.point(v)[0] / 3;
      g[1] += horizon.mesh.point(v)[1] / 3;
    }
    const bool in_first = g[0] > 5.5 && g[0] < 12.5 && g[1] > 5.5 && g[1] < 9.5;
    const bool in_cross = (g[0] > 20.3 && g[0] < 30.3 && g[1] > 20.3 && g[1] < 24.3) ||
                          (g[0] > 25.3 && g[0] < 29.3 && g[1] > 15.3 && g[1] < 35.3);
    EXPECT_FALSE(in_first || in_cross) << g[0] << ' ' << g[1];
  }
  EXPECT_GT(report.nodes_dropped, 0U);            // the nodes 0.3 from the second pair's edges
  EXPECT_LT(report.max_vertical_distance, 1e-9);  // a plane: leaving nodes out costs nothing
  EXPECT_GT(report.min_angle, 10.0);
  EXPECT_EQ(horizon.face_part.size(), horizon.mesh.n_faces());
}

TEST(HorizonTriangulation, APolygonOutsideTheHorizonIsRefusedNamingIt) {
  Surface horizon;
  plane_grid(horizon);
  PolylineSet polygons;
  polygons.lines.push_back(ring({{35, 35}, {45, 35}, {45, 38}}, false));
  polygons.lines.back().name = "F9";
  HorizonTriangulationReport report;
  try {
    triangulate_horizon(horizon, polygons, 0.5, report);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "polygon F9: its edge from vertex 0 lies outside horizon plane");
  }
}

}  // namespace
}  // namespace basinmesh::delaunay
