#include "boundary_mesh.hpp"

#include "spatial_sort.hpp"

#include <algorithm>
#include <numbers>

namespace basinmesh::delaunay {

namespace {

double distance(const Vec2& a, const Vec2& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  return std::sqrt(dx * dx + dy * dy);
}

// The sine of the triangle's smallest angle (opposite its shortest edge): 2 area / (b c).
double smallest_angle_sine(const Vec2& a, const Vec2& b, const Vec2& c) {
  double l[3] = {distance(b, c), distance(c, a), distance(a, b)};
  std::sort(l, l + 3);
  const double twice_area = std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  return twice_area / (l[1] * l[2]);
}

Vec2 circumcentre(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double bx = b[0] - a[0], by = b[1] - a[1], cx = c[0] - a[0], cy = c[1] - a[1];
  const double d = 2 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  return {a[0] + (cy * b2 - by * c2) / d, a[1] + (bx * c2 - cx * b2) / d};
}

// Weights of the graph's points: the mean length of their segment edges, else of all their edges.
std::vector<double> boundary_weights(const Triangulation& tri) {
  const auto n = tri.point_count();
  std::vector<double> sum(n, 0), on_segments(n, 0), all(n, 0), count(n, 0);
  for (std::int32_t e = 0; e < static_cast<std::int32_t>(3 * tri.slot_count()); ++e) {
    const std::int32_t a = tri.vertex(e), b = tri.vertex(Triangulation::next(e));
    if (a == Triangulation::kInfinite || b == Triangulation::kInfinite) continue;
    const double length = distance(tri.point(a), tri.point(b));
    all[a] += length;
    count[a] += 1;
    if (tri.constrained(e)) {  // each half-edge counts for the point it leaves, its twin for the other
      sum[a] += length;
      on_segments[a] += 1;
    }
  }
  std::vector<double> weight(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    weight[i] = on_segments[i] > 0 ? sum[i] / on_segments[i] : count[i] > 0 ? all[i] / count[i] : 0;
  return weight;
}

// Inserts the points along the Hilbert curve, giving each its weight, but none closer than its
// weight times `clearance` to a corner of the triangle it falls in: the midpoints of the edges that
// fan out from a point would otherwise crowd. Returns how many went in.
std::size_t insert_spaced(Triangulation& tri, const std::vector<Vec2>& points, const std::vector<double>& weights,
                          double clearance, std::vector<double>& weight) {
  std::size_t inserted = 0;
  for (const std::int32_t k : insertion_order(points))
    if (tri.insert_point(points[k], weights[k] * clearance) != Triangulation::kNone) {
      weight.push_back(weights[k]);
      ++inserted;
    }
  return inserted;
}

}  // namespace

TriangleMesh2D mesh_from_boundary(const TriangleMesh2D& graph, Region region, const BoundaryMeshSettings& settings,
                                  BoundaryMeshReport& report) {
  Triangulation tri = triangulate_graph(graph);
  report = {};
  report.triangulation.insertion = tri.report();
  const auto given = static_cast<std::int32_t>(tri.point_count());
  std::vector<double> weight = boundary_weights(tri);
  std::vector<Vec2> points;
  std::vector<double> weights;

  for (;;) {  // split the long edges until none is left
    const auto kept = region_triangles(tri, graph, region, report.triangulation);
    points.clear();
    weights.clear();
    for (std::int32_t e = 0; e < static_cast<std::int32_t>(3 * tri.slot_count()); ++e) {
      const std::int32_t f = tri.twin(e);
      if (kept[e / 3] == 0 || tri.constrained(e) || (kept[f / 3] != 0 && f < e)) continue;
      const std::int32_t a = tri.vertex(e), b = tri.vertex(Triangulation::next(e));
      const double w = (weight[a] + weight[b]) / 2;
      const Vec2 &pa = tri.point(a), &pb = tri.point(b);
      if (distance(pa, pb) <= settings.split_ratio * w) continue;
      points.push_back({(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2});
      weights.push_back(w);
    }
    const std::size_t inserted = insert_spaced(tri, points, weights, settings.split_ratio / 2, weight);
    report.midpoints += inserted;
    ++report.split_passes;
    // What is left are edges whose midpoints would crowd a point: a few more each pass, for many passes.
    if (inserted * 1000 < tri.point_count()) break;
  }

  for (int pass = 0; pass < settings.smoothing; ++pass)
    for (auto id = given; id < static_cast<std::int32_t>(tri.point_count()); ++id) {
      const std::int32_t start = tri.edge_from(id);
      if (start == Triangulation::kNone) continue;
      Vec2 mean{0, 0};
      int neighbours = 0;
      bool inner = true;
      std::int32_t e = start;
      do {
        const std::int32_t u = tri.vertex(Triangulation::next(e));
        inner = inner && u != Triangulation::kInfinite;
        if (!inner) break;
        mean[0] += tri.point(u)[0];
        mean[1] += tri.point(u)[1];
        ++neighbours;
        e = tri.twin(Triangulation::prev(e));
      } while (e != start);
      if (inner) tri.move_point(id, {mean[0] / neighbours, mean[1] / neighbours});
    }

  const double target = std::sin(settings.min_angle * std::numbers::pi / 180);
  for (int round = 0; round < settings.quality_rounds; ++round) {
    const auto kept = region_triangles(tri, graph, region, report.triangulation);
    points.clear();
    weights.clear();
    for (std::int32_t t = 0; t < static_cast<std::int32_t>(tri.slot_count()); ++t) {
      if (kept[t] == 0) continue;
      const std::int32_t a = tri.vertex(3 * t), b = tri.vertex(3 * t + 1), c = tri.vertex(3 * t + 2);
      if (smallest_angle_sine(tri.point(a), tri.point(b), tri.point(c)) >= target) continue;
      const Vec2 centre = circumcentre(tri.point(a), tri.point(b), tri.point(c));
      const std::int32_t at =
          std::isfinite(centre[0]) && std::isfinite(centre[1]) ? tri.find(centre) : Triangulation::kNone;
      if (at == Triangulation::kNone || kept[at] == 0) continue;  // outside the region: left as it is
      points.push_back(centre);
      weights.push_back((weight[a] + weight[b] + weight[c]) / 3);
    }
    const std::size_t inserted = insert_spaced(tri, points, weights, settings.split_ratio / 4, weight);
    if (inserted == 0) break;
    report.circumcentres += inserted;
  }

  const auto kept = region_triangles(tri, graph, region, report.triangulation);
  auto mesh = extract_mesh(tri, graph, kept, {NamedArray{"h", 1, weight}}, report.triangulation);
  double smallest = 1;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const double s = smallest_angle_sine(mesh.point(mesh.triangles[3 * t]), mesh.point(mesh.triangles[3 * t + 1]),
                                         mesh.point(mesh.triangles[3 * t + 2]));
    smallest = std::min(smallest, s);
    report.below_angle += s < target ? 1 : 0;
  }
  report.min_angle = std::asin(std::min(1.0, smallest)) * 180 / std::numbers::pi;
  return mesh;
}

}  // namespace basinmesh::delaunay
