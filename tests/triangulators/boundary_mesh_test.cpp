// Meshes from a boundary alone: the boundary kept as given, the triangles Delaunay but for the
// segments, the region's area, the size the boundary asks for, and the angle target met.
#include "boundary_mesh.hpp"
#include "exact_predicates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>

namespace basinmesh::delaunay {
namespace {

// A closed loop of `count` points on a circle (or a square's sides when `square`), as segments.
void add_loop(TriangleMesh2D& graph, double cx, double cy, double r, int count, bool square, std::int32_t label) {
  const auto first = static_cast<std::int32_t>(graph.point_count());
  for (int k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) / count;
    if (square) {
      const int side = 4 * k / count;
      const double s = 4 * t - side;
      const double corners[5][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {-1, -1}};
      graph.points.insert(graph.points.end(),
                          {cx + r * (corners[side][0] + s * (corners[side + 1][0] - corners[side][0])),
                           cy + r * (corners[side][1] + s * (corners[side + 1][1] - corners[side][1]))});
    } else {
      graph.points.insert(graph.points.end(),
                          {cx + r * std::cos(2 * std::numbers::pi * t), cy + r * std::sin(2 * std::numbers::pi * t)});
    }
    graph.segments.insert(graph.segments.end(), {first + k, first + (k + 1) % count});
    graph.segment_labels.push_back(label);
  }
}

double area_of(const TriangleMesh2D& mesh) {
  double area = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto a = mesh.point(mesh.triangles[3 * t]), b = mesh.point(mesh.triangles[3 * t + 1]),
               c = mesh.point(mesh.triangles[3 * t + 2]);
    const double twice = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    EXPECT_GT(orient2d(a, b, c), 0) << "triangle " << t;
    area += twice / 2;
  }
  return area;
}

void expect_constrained_delaunay(const TriangleMesh2D& mesh) {
  std::set<std::pair<std::int32_t, std::int32_t>> segments;
  for (std::size_t s = 0; s < mesh.segment_count(); ++s) {
    segments.insert({mesh.segments[2 * s], mesh.segments[2 * s + 1]});
    segments.insert({mesh.segments[2 * s + 1], mesh.segments[2 * s]});
  }
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> opposite;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int i = 0; i < 3; ++i)
      opposite[{mesh.triangles[3 * t + i], mesh.triangles[3 * t + (i + 1) % 3]}] = mesh.triangles[3 * t + (i + 2) % 3];
  std::size_t not_delaunay = 0;
  for (const auto& [edge, c] : opposite) {
    const auto twin = opposite.find({edge.second, edge.first});
    if (twin == opposite.end()) {
      EXPECT_EQ(segments.count(edge), 1U) << "a border edge that is no segment";
      continue;
    }
    if (segments.count(edge) != 0) continue;
    not_delaunay +=
        incircle(mesh.point(edge.first), mesh.point(edge.second), mesh.point(c), mesh.point(twin->second)) > 0;
  }
  EXPECT_EQ(not_delaunay, 0U);
}

TEST(BoundaryMesh, AUnitSquareWithAHundredPointsPerSide) {
  TriangleMesh2D graph;
  add_loop(graph, 0.5, 0.5, 0.5, 400, true, 7);
  BoundaryMeshReport report;
  const auto mesh = mesh_from_boundary(graph, Region::parity, {}, report);
  EXPECT_NEAR(area_of(mesh), 1.0, 1e-12);
  EXPECT_EQ(mesh.segment_count(), 400U);  // the boundary as given: no point added on it
  EXPECT_EQ(std::count(mesh.segment_labels.begin(), mesh.segment_labels.end(), 7), 400);
  expect_constrained_delaunay(mesh);
  EXPECT_GE(report.min_angle, 20.0);
  EXPECT_EQ(report.below_angle, 0U);
  // Edges about h = 0.01 long: an equilateral mesh of that size has 2 / (sqrt(3) h^2) = 11,547 points.
  EXPECT_GT(mesh.point_count(), 11000U);
  EXPECT_LT(mesh.point_count(), 17000U);
  ASSERT_EQ(mesh.point_data.size(), 1U);
  EXPECT_EQ(mesh.point_data[0].name, "h");
  for (double h : mesh.point_data[0].values) EXPECT_NEAR(h, 0.01, 1e-9);
  // The input points are kept, in their order, first.
  for (std::size_t i = 0; i < graph.point_count(); ++i) {
    EXPECT_EQ(mesh.point(i)[0], graph.point(i)[0]);
    EXPECT_EQ(mesh.point(i)[1], graph.point(i)[1]);
  }
}

TEST(BoundaryMesh, ADiskWithAFinerHoleGradesBetweenTheTwo) {
  TriangleMesh2D graph;
  add_loop(graph, 0, 0, 1, 120, false, 1);       // h about 0.052
  add_loop(graph, 0.2, 0, 0.25, 150, false, 2);  // h about 0.010
  BoundaryMeshReport report;
  const auto mesh = mesh_from_boundary(graph, Region::parity, {}, report);
  const double polygon_area = [] {
    const auto ring = [](double r, int n) { return n * r * r * std::sin(2 * std::numbers::pi / n) / 2; };
    return ring(1, 120) - ring(0.25, 150);
  }();
  EXPECT_NEAR(area_of(mesh), polygon_area, 1e-12);
  EXPECT_EQ(mesh.segment_count(), 270U);
  expect_constrained_delaunay(mesh);
  EXPECT_GE(report.min_angle, 20.0);
  // The size grades from the hole's to the border's: h spans both.
  const auto& h = mesh.point_data[0].values;
  EXPECT_NEAR(*std::min_element(h.begin(), h.end()), 2 * std::numbers::pi * 0.25 / 150, 1e-3);
  EXPECT_NEAR(*std::max_element(h.begin(), h.end()), 2 * std::numbers::pi / 120, 1e-3);
}

TEST(BoundaryMesh, ASeededHoleAndTheSeedsRuleGiveMorePoints) {
  TriangleMesh2D graph;
  add_loop(graph, 0, 0, 1, 200, true, 1);
  add_loop(graph, 0, 0, 0.3, 60, true, 2);
  graph.holes = {0, 0};
  BoundaryMeshReport bamg_rule, seed_rule;
  const auto mesh = mesh_from_boundary(graph, Region::hull, {}, bamg_rule);
  EXPECT_NEAR(area_of(mesh), 4 - 0.36, 1e-12);
  BoundaryMeshSettings seed;
  seed.split_ratio = 1;
  const auto finer = mesh_from_boundary(graph, Region::hull, seed, seed_rule);
  EXPECT_NEAR(area_of(finer), 4 - 0.36, 1e-12);
  EXPECT_GT(finer.point_count(), mesh.point_count() * 3 / 2);
  expect_constrained_delaunay(finer);
}

TEST(BoundaryMesh, GeneratedStarShapedDomainsWithHolesAreMeshedWhole) {
  // Non-convex borders with sharp spikes, a hole in some, boundary densities varying tenfold: the mesh
  // covers the polygon's area exactly, keeps every boundary segment, and is constrained Delaunay.
  std::mt19937_64 random(31);
  std::uniform_real_distribution<double> radius(0.3, 1.0), unit(0, 1);
  for (int trial = 0; trial < 25; ++trial) {
    TriangleMesh2D graph;
    const int spikes = 5 + trial % 7, per_spike = 4 + trial % 5;
    std::vector<Vec2> border;
    for (int k = 0; k < spikes * per_spike; ++k) {
      const double angle = 2 * std::numbers::pi * k / (spikes * per_spike);
      const double r = k % per_spike == 0 ? 1.0 : radius(random) * (trial % 2 == 0 ? 1 : 0.5 + 0.5 * unit(random));
      border.push_back({r * std::cos(angle), r * std::sin(angle)});
    }
    double area = 0;
    for (std::size_t k = 0; k < border.size(); ++k) {
      const auto& a = border[k];
      const auto& b = border[(k + 1) % border.size()];
      area += (a[0] * b[1] - a[1] * b[0]) / 2;
      graph.points.insert(graph.points.end(), {a[0], a[1]});
      graph.segments.insert(graph.segments.end(),
                            {static_cast<std::int32_t>(k), static_cast<std::int32_t>((k + 1) % border.size())});
      graph.segment_labels.push_back(1);
    }
    if (trial % 3 == 0) {  // a small square hole at the centre, much finer than the border
      const auto first = static_cast<std::int32_t>(graph.point_count());
      const double h = 0.05;
      const double corners[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
      for (int k = 0; k < 4; ++k) {
        graph.points.insert(graph.points.end(), {corners[k][0], corners[k][1]});
        graph.segments.insert(graph.segments.end(), {first + k, first + (k + 1) % 4});
        graph.segment_labels.push_back(2);
      }
      area -= 4 * h * h;
    }
    BoundaryMeshReport report;
    const auto mesh = mesh_from_boundary(graph, Region::parity, {}, report);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_NEAR(area_of(mesh), area, 1e-12);
    EXPECT_EQ(mesh.segment_count(), graph.segment_count());
    expect_constrained_delaunay(mesh);
    // Small angles are left where the border itself is sharp (a corner below 60 degrees, the bound of
    // circumcentre refinement): at most three per such corner (seen here: up to about two).
    int sharp = 0;
    for (std::size_t k = 0; k < border.size(); ++k) {
      const auto& a = border[(k + border.size() - 1) % border.size()];
      const auto& p = border[k];
      const auto& b = border[(k + 1) % border.size()];
      const double ux = a[0] - p[0], uy = a[1] - p[1], wx = b[0] - p[0], wy = b[1] - p[1];
      const double inside = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy);  // counter-clockwise border
      sharp += inside < 0 && -inside < std::numbers::pi / 3 ? 1 : 0;
    }
    EXPECT_LE(report.below_angle, static_cast<std::size_t>(3 * sharp));
  }
}

}  // namespace
}  // namespace basinmesh::delaunay
