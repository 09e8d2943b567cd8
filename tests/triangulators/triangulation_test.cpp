// Every triangulation checked as a whole: counter-clockwise triangles, an empty circumcircle across
// every edge that is no segment (exact predicates), each segment present as edges, the area of the
// convex hull (or of the carved region), and Euler's count 2n - 2 - h.
#include "exact_predicates.hpp"
#include "triangulate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>

namespace basinmesh::delaunay {
namespace {

using Edge = std::pair<std::int32_t, std::int32_t>;

TriangleMesh2D graph_of(const std::vector<Vec2>& points) {
  TriangleMesh2D graph;
  for (const auto& p : points) graph.points.insert(graph.points.end(), {p[0], p[1]});
  return graph;
}

// Andrew's monotone chain, keeping collinear points on the hull: their number, and the hull's area.
std::pair<std::size_t, double> hull_of(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  std::vector<Vec2> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const auto start = hull.size();
    for (const auto& q : p) {
      while (hull.size() >= start + 2 && orient2d(hull[hull.size() - 2], hull.back(), q) < 0) hull.pop_back();
      hull.push_back(q);
    }
    hull.pop_back();
    std::reverse(p.begin(), p.end());
  }
  double area = 0;  // relative to the first hull point: far from the origin, products would cancel
  for (std::size_t i = 1; i + 1 < hull.size(); ++i) {
    const Vec2 a{hull[i][0] - hull[0][0], hull[i][1] - hull[0][1]};
    const Vec2 b{hull[i + 1][0] - hull[0][0], hull[i + 1][1] - hull[0][1]};
    area += a[0] * b[1] - a[1] * b[0];
  }
  return {hull.size(), area / 2};
}

double area_of(const TriangleMesh2D& mesh) {
  double area = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto a = mesh.point(mesh.triangles[3 * t]), b = mesh.point(mesh.triangles[3 * t + 1]),
               c = mesh.point(mesh.triangles[3 * t + 2]);
    area += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
  }
  return area;
}

// Checks orientation, conformity and the empty-circle property; returns the number of edges checked.
std::size_t check_delaunay(const TriangleMesh2D& mesh) {
  std::set<Edge> segments;
  for (std::size_t s = 0; s < mesh.segment_count(); ++s) {
    segments.insert({mesh.segments[2 * s], mesh.segments[2 * s + 1]});
    segments.insert({mesh.segments[2 * s + 1], mesh.segments[2 * s]});
  }
  std::map<Edge, std::int32_t> opposite;  // half-edge -> the vertex opposite it
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::int32_t* v = &mesh.triangles[3 * t];
    EXPECT_GT(orient2d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2])), 0) << "triangle " << t;
    for (int i = 0; i < 3; ++i)
      EXPECT_TRUE(opposite.emplace(Edge{v[i], v[(i + 1) % 3]}, v[(i + 2) % 3]).second)
          << "half-edge " << v[i] << ' ' << v[(i + 1) % 3] << " twice";
  }
  std::size_t checked = 0;
  for (const auto& [edge, c] : opposite) {
    const auto twin = opposite.find({edge.second, edge.first});
    if (twin == opposite.end() || segments.count(edge) != 0) continue;
    ++checked;
    EXPECT_LE(incircle(mesh.point(edge.first), mesh.point(edge.second), mesh.point(c), mesh.point(twin->second)), 0)
        << "edge " << edge.first << ' ' << edge.second << " is not Delaunay";
  }
  return checked;
}

void expect_segments_are_edges(const TriangleMesh2D& mesh) {
  std::set<Edge> edges;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int i = 0; i < 3; ++i) edges.insert({mesh.triangles[3 * t + i], mesh.triangles[3 * t + (i + 1) % 3]});
  for (std::size_t s = 0; s < mesh.segment_count(); ++s)
    EXPECT_GE(edges.count({mesh.segments[2 * s], mesh.segments[2 * s + 1]}) +
                  edges.count({mesh.segments[2 * s + 1], mesh.segments[2 * s]}),
              1U)
        << "segment edge " << s;
}

std::set<std::array<std::int32_t, 3>> triangle_set(const TriangleMesh2D& mesh, const std::vector<std::int32_t>& id) {
  std::set<std::array<std::int32_t, 3>> set;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    std::array<std::int32_t, 3> v{id[mesh.triangles[3 * t]], id[mesh.triangles[3 * t + 1]],
                                  id[mesh.triangles[3 * t + 2]]};
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
    set.insert(v);
  }
  return set;
}

void expect_whole_hull(const std::vector<Vec2>& points, const TriangleMesh2D& mesh, std::size_t distinct) {
  const auto [h, hull_area] = hull_of(points);
  EXPECT_EQ(mesh.point_count(), distinct);
  EXPECT_EQ(mesh.triangle_count(), 2 * distinct - 2 - h);
  EXPECT_NEAR(area_of(mesh), hull_area, 1e-12 * hull_area);
  EXPECT_GT(check_delaunay(mesh), 0U);
}

TEST(Delaunay, RandomPointsGiveTheDelaunayTriangulationOfTheirHull) {
  for (unsigned seed : {1U, 2U, 3U}) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> u(-1e3, 1e3);
    std::vector<Vec2> points(3000);
    for (auto& p : points) p = {u(random), u(random)};
    TriangulateReport report;
    const auto mesh = triangulate(graph_of(points), Region::hull, report);
    expect_whole_hull(points, mesh, points.size());
    EXPECT_EQ(report.insertion.duplicates, 0U);
  }
}

TEST(Delaunay, PointsInGeneralPositionGiveTheSameTrianglesInAnyInputOrder) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec2> points(2000);
  for (auto& p : points) p = {u(random), u(random)};
  std::vector<std::int32_t> identity(points.size()), reversed_id(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    identity[i] = static_cast<std::int32_t>(i);
    reversed_id[i] = static_cast<std::int32_t>(points.size() - 1 - i);
  }
  auto reversed = points;
  std::reverse(reversed.begin(), reversed.end());
  TriangulateReport report;
  EXPECT_EQ(triangle_set(triangulate(graph_of(points), Region::hull, report), identity),
            triangle_set(triangulate(graph_of(reversed), Region::hull, report), reversed_id));
}

TEST(Delaunay, AGridOfCocircularPointsIsTriangulatedWithCollinearHullPoints) {
  std::vector<Vec2> points;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 30; ++j) points.push_back({0.1 * i, 0.1 * j});  // 0.1 is inexact: rounding at play
  TriangulateReport report;
  const auto mesh = triangulate(graph_of(points), Region::hull, report);
  expect_whole_hull(points, mesh, points.size());
  EXPECT_EQ(mesh.triangle_count(), 2U * 39 * 29);
}

TEST(Delaunay, DuplicatePointsAreMergedAndReported) {
  std::vector<Vec2> points;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) points.push_back({static_cast<double>(i), static_cast<double>(j)});
  const auto distinct = points.size();
  for (std::size_t i = 0; i < distinct; i += 3) points.push_back(points[i]);
  points.push_back(points[0]);
  TriangulateReport report;
  const auto mesh = triangulate(graph_of(points), Region::hull, report);
  EXPECT_EQ(report.insertion.duplicates, points.size() - distinct);
  EXPECT_EQ(report.unused_points, points.size() - distinct);
  expect_whole_hull(points, mesh, distinct);
}

TEST(Delaunay, TheEarliestOfEqualPointsStaysWithItsValues) {
  // The insertion order is not the input order: whichever copy goes in first, point 0 stays.
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec2> points(500);
  for (auto& p : points) p = {u(random), u(random)};
  for (int k = 0; k < 50; ++k) points.push_back(points[static_cast<std::size_t>(k)]);
  auto graph = graph_of(points);
  NamedArray id{"id", 1, {}};
  for (std::size_t i = 0; i < points.size(); ++i) id.values.push_back(static_cast<double>(i));
  graph.point_data.push_back(id);
  TriangulateReport report;
  const auto mesh = triangulate(graph, Region::hull, report);
  ASSERT_EQ(mesh.point_count(), 500U);
  for (std::size_t i = 0; i < 500; ++i) {
    EXPECT_EQ(mesh.point_data[0].values[i], static_cast<double>(i));
    EXPECT_EQ(mesh.point(i), points[i]);
  }
}

TEST(Delaunay, SteinerPointsGoInAndMoveKeepingTheTriangulationDelaunay) {
  std::vector<Vec2> corners{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  auto graph = graph_of(corners);
  graph.segments = {0, 1, 1, 2, 2, 3, 3, 0};
  Triangulation tri = triangulate_graph(graph);
  std::mt19937_64 random(4);
  std::uniform_real_distribution<double> u(0.1, 3.9);
  for (int k = 0; k < 300; ++k) EXPECT_EQ(tri.insert_point({u(random), u(random)}), 4 + k);
  EXPECT_EQ(tri.insert_point({2, 0}), Triangulation::kNone);        // on a segment: refused
  EXPECT_EQ(tri.insert_point(tri.point(10)), 10);                   // on a point: that point
  EXPECT_EQ(tri.insert_point({1, 1}, 10.0), Triangulation::kNone);  // within the clearance of a corner
  for (std::int32_t id = 4; id < 304; ++id) {
    const Vec2 p = tri.point(id);
    tri.move_point(id, {std::clamp(p[0] + 0.05, 0.1, 3.9), p[1]});
  }
  EXPECT_FALSE(tri.move_point(0, {0.5, 0.5}));  // a corner, on segments: not moved
  TriangulateReport report;
  const auto mesh = extract_mesh(tri, graph, region_triangles(tri, graph, Region::parity, report), {}, report);
  EXPECT_EQ(mesh.point_count(), 304U);  // the corners and the 300 points: the repeated one is merged
  EXPECT_NEAR(area_of(mesh), 16, 1e-12);
  EXPECT_GT(check_delaunay(mesh), 800U);
}

TEST(Delaunay, HoleSeedsOutsideOrOnASegmentAreCountedAndIgnored) {
  auto graph = graph_of({{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}});
  graph.segments = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};
  graph.holes = {9, 9, 2, 1, 2, 2};  // outside, on the inner loop, inside it
  TriangulateReport report;
  const auto mesh = triangulate(graph, Region::hull, report);
  EXPECT_EQ(report.stray_holes, 1U);
  EXPECT_EQ(report.seeds_on_segments, 1U);
  EXPECT_NEAR(area_of(mesh), 16 - 4, 1e-12);
}

TEST(Delaunay, PointsOnACircleAroundTheirCentre) {
  std::vector<Vec2> points{{0, 0}};
  for (int k = 0; k < 720; ++k) points.push_back({std::cos(k * M_PI / 360), std::sin(k * M_PI / 360)});
  TriangulateReport report;
  const auto mesh = triangulate(graph_of(points), Region::hull, report);
  expect_whole_hull(points, mesh, points.size());
}

TEST(Delaunay, CollinearPointsAreRefusedAndOneMorePointMakesAFan) {
  std::vector<Vec2> points;
  for (int k = 0; k < 50; ++k) points.push_back({0.5 * k, 1.5 * k});
  TriangulateReport report;
  try {
    (void)triangulate(graph_of(points), Region::hull, report);
    FAIL() << "collinear points were triangulated";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "every point lies on one line: no triangle");
  }
  points.push_back({10, 0});
  const auto mesh = triangulate(graph_of(points), Region::hull, report);
  EXPECT_EQ(mesh.triangle_count(), 49U);
  expect_whole_hull(points, mesh, points.size());
}

TriangleMesh2D square_with_hole(int per_side, std::mt19937_64& random, std::size_t inside) {
  TriangleMesh2D graph;
  const auto loop = [&](double lo, double hi, std::int32_t label) {
    const auto first = static_cast<std::int32_t>(graph.point_count());
    const double corners[4][2] = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
    for (int side = 0; side < 4; ++side)
      for (int k = 0; k < per_side; ++k) {
        const double t = static_cast<double>(k) / per_side;
        const auto* a = corners[side];
        const auto* b = corners[(side + 1) % 4];
        graph.points.insert(graph.points.end(), {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
      }
    const auto count = static_cast<std::int32_t>(4 * per_side);
    for (std::int32_t k = 0; k < count; ++k) {
      graph.segments.insert(graph.segments.end(), {first + k, first + (k + 1) % count});
      graph.segment_labels.push_back(label);
    }
  };
  loop(0, 1, 1);
  loop(0.3, 0.6, 2);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t k = 0; k < inside; ++k) graph.points.insert(graph.points.end(), {u(random), u(random)});
  return graph;
}

TEST(Delaunay, ASquareWithAHoleCarvedByParityOrByASeed) {
  std::mt19937_64 random(9);
  const auto graph = square_with_hole(25, random, 4000);
  TriangulateReport report;
  const auto by_parity = triangulate(graph, Region::parity, report);
  EXPECT_NEAR(area_of(by_parity), 1 - 0.09, 1e-12);
  EXPECT_EQ(by_parity.segment_count(), 200U);  // 100 edges per loop, each once
  EXPECT_EQ(std::count(by_parity.segment_labels.begin(), by_parity.segment_labels.end(), 2), 100);
  EXPECT_GT(report.unused_points, 300U);  // the random points inside the hole
  check_delaunay(by_parity);
  auto seeded = graph;
  seeded.holes = {0.45, 0.45};
  const auto by_seed = triangulate(seeded, Region::hull, report);
  EXPECT_EQ(by_seed.triangle_count(), by_parity.triangle_count());
  EXPECT_NEAR(area_of(by_seed), 1 - 0.09, 1e-12);
}

TEST(Delaunay, EverySegmentIsAnEdgeAndTheRestIsDelaunay) {
  // Random non-crossing segments: chords of a fan from one point, and a zigzag through the cloud.
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec2> points(5000);
  for (auto& p : points) p = {u(random), u(random)};
  auto graph = graph_of(points);
  points.push_back({0.5, -0.5});
  graph.points.insert(graph.points.end(), {0.5, -0.5});
  const auto hub = static_cast<std::int32_t>(points.size() - 1);
  for (std::int32_t k = 0; k < 40; ++k) graph.segments.insert(graph.segments.end(), {hub, k * 100});
  TriangulateReport report;
  const auto mesh = triangulate(graph, Region::hull, report);
  expect_segments_are_edges(mesh);
  // Each chord is one edge unless a point lies exactly on it (none does here).
  EXPECT_EQ(mesh.segment_count(), 40U);
  EXPECT_EQ(report.insertion.segment_splits, 0U);
  EXPECT_GT(check_delaunay(mesh), 10000U);
  EXPECT_EQ(mesh.triangle_count(), 2 * points.size() - 2 - hull_of(points).first);
}

TEST(Delaunay, ASegmentThroughPointsIsCutThereAndARepeatedOneKeptOnce) {
  std::vector<Vec2> points;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) points.push_back({static_cast<double>(i), static_cast<double>(j)});
  auto graph = graph_of(points);
  graph.segments = {0, 120, 120, 0, 5, 5};  // the diagonal through 9 grid points, again reversed, empty
  TriangulateReport report;
  const auto mesh = triangulate(graph, Region::hull, report);
  EXPECT_EQ(mesh.segment_count(), 10U);
  EXPECT_EQ(report.insertion.segment_splits, 9U);
  EXPECT_EQ(report.insertion.duplicate_segments, 11U);  // 10 edges given again, and the empty one
  check_delaunay(mesh);
}

TEST(Delaunay, CrossingSegmentsAreRefusedNamingBoth) {
  auto graph = graph_of({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  graph.segments = {0, 2, 1, 3};
  TriangulateReport report;
  try {
    (void)triangulate(graph, Region::hull, report);
    FAIL() << "crossing segments were accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "segment 1 (2 0 to 0 2) crosses segment 0 at its edge (2 2 to 0 0): segments may meet only at "
                 "their end points; insert the crossing point into both");
  }
}

TEST(Delaunay, ManyGeneratedGraphsNearDegenerateAndFarFromTheOrigin) {
  // Point sets that break naive codes: a grid jittered by an ulp (at 0 that is a subnormal, where
  // expansion arithmetic underflows and the rational fallback decides), clusters, points on a few lines,
  // all far from the origin or tiny; segments taken from a first triangulation's edges (so none cross),
  // some of them repeated. Each result: Delaunay but for its segments, every segment there, the hull's area.
  std::mt19937_64 random(99);
  for (int trial = 0; trial < 60; ++trial) {
    const double offset = trial % 3 == 0 ? 1e6 : trial % 3 == 1 ? -3.5e3 : 0.0;
    const double scale = trial % 4 == 0 ? 1e-6 : 1.0;
    std::vector<Vec2> points;
    std::uniform_int_distribution<int> ulps(-1, 1), kind(0, 2);
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 400; ++k) {
      Vec2 p;
      switch (kind(random)) {
        case 0:  // a grid, an ulp off
          p = {offset + scale * (k % 20), offset + scale * (k / 20)};
          for (auto& c : p)
            for (int n = ulps(random); n != 0; n -= n > 0 ? 1 : -1) c = std::nextafter(c, n > 0 ? INFINITY : -INFINITY);
          break;
        case 1:  // a tight cluster
          p = {offset + scale * (7 + 1e-9 * u(random)), offset + scale * (7 + 1e-9 * u(random))};
          break;
        default:  // on one of three lines
          p = {offset + scale * 20 * u(random), 0};
          p[1] = offset + scale * ((k % 3) * 5 + 0.25 * ((p[0] - offset) / scale));
      }
      points.push_back(p);
    }
    TriangulateReport report;
    const auto first = triangulate(graph_of(points), Region::hull, report);
    {
      SCOPED_TRACE("first of trial " + std::to_string(trial));
      check_delaunay(first);
    }
    auto graph = graph_of(points);
    std::vector<std::int32_t> id(first.point_count());  // the first mesh's points are the unique ones, in order
    for (std::size_t i = 0, j = 0; i < points.size() && j < id.size(); ++i)
      if (points[i] == first.point(j)) id[j++] = static_cast<std::int32_t>(i);
    std::uniform_int_distribution<std::size_t> pick(0, first.triangle_count() - 1);
    for (int s = 0; s < 60; ++s) {
      const std::size_t t = pick(random);
      const int i = s % 3;
      graph.segments.insert(graph.segments.end(),
                            {id[first.triangles[3 * t + i]], id[first.triangles[3 * t + (i + 1) % 3]]});
    }
    const auto mesh = triangulate(graph, Region::hull, report);
    EXPECT_EQ(mesh.triangle_count(), first.triangle_count()) << trial;
    SCOPED_TRACE("constrained, trial " + std::to_string(trial));
    check_delaunay(mesh);
    expect_segments_are_edges(mesh);
    const auto [h, hull_area] = hull_of(points);
    EXPECT_NEAR(area_of(mesh), hull_area, 1e-9 * hull_area) << trial;
  }
}

TEST(Delaunay, BadInputIsRefusedWithWhatIsWrong) {
  TriangulateReport report;
  auto graph = graph_of({{0, 0}, {1, 0}, {0, std::nan("")}});
  EXPECT_THROW(
      {
        try {
          (void)triangulate(graph, Region::hull, report);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "point 2 is not finite");
          throw;
        }
      },
      std::invalid_argument);
  graph = graph_of({{0, 0}, {1, 0}, {0, 2e61}});
  try {
    (void)triangulate(graph, Region::hull, report);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 40), "point 2 lies beyond 1e60 from the origin");
  }
  graph = graph_of({{0, 0}, {1, 0}, {0, 1}});
  graph.segments = {0, 3};
  try {
    (void)triangulate(graph, Region::hull, report);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "segment 0: point 3 does not exist (there are 3 points)");
  }
}

}  // namespace
}  // namespace basinmesh::delaunay
