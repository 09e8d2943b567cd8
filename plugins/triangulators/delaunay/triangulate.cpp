#include "triangulate.hpp"

#include "exact_predicates.hpp"

#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace basinmesh::delaunay {

namespace {

void check_graph(const TriangleMesh2D& graph) {
  const auto n = graph.point_count();
  if (graph.points.size() % 2 != 0) throw std::invalid_argument("the points hold an odd number of coordinates");
  // Half-edge slots are 32-bit: 12 per point must stay below 2^31.
  if (n > (std::size_t{1} << 27))
    throw std::invalid_argument("too many points: " + std::to_string(n) + " (at most 2^27 = 134217728)");
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 2; ++k) {
      const double c = graph.points[2 * i + k];
      if (!std::isfinite(c)) throw std::invalid_argument("point " + std::to_string(i) + " is not finite");
      // The in-circle test's fourth powers of differences must stay below the doubles' largest.
      if (std::abs(c) > 1e60)
        throw std::invalid_argument("point " + std::to_string(i) +
                                    " lies beyond 1e60 from the origin (a coordinate "
                                    "of " +
                                    std::to_string(c) + "): the predicates' products would overflow");
    }
  for (std::size_t s = 0; s < graph.segment_count(); ++s)
    for (int k = 0; k < 2; ++k) {
      const auto id = graph.segments[2 * s + k];
      if (id < 0 || static_cast<std::size_t>(id) >= n)
        throw std::invalid_argument("segment " + std::to_string(s) + ": point " + std::to_string(id) +
                                    " does not exist (there are " + std::to_string(n) + " points)");
    }
  if (!graph.segment_labels.empty() && graph.segment_labels.size() != graph.segment_count())
    throw std::invalid_argument(std::to_string(graph.segment_labels.size()) + " segment labels for " +
                                std::to_string(graph.segment_count()) + " segments");
  for (const auto& array : graph.point_data)
    if (array.components < 1 || array.values.size() != n * static_cast<std::size_t>(array.components))
      throw std::invalid_argument("point array " + array.name + " holds " + std::to_string(array.values.size()) +
                                  " values, not " + std::to_string(array.components) + " per point");
  for (double h : graph.holes)
    if (!std::isfinite(h)) throw std::invalid_argument("a hole seed is not finite");
}

// Removes, from the triangle holding the seed, every triangle reached without crossing a segment.
void carve_hole(const Triangulation& tri, std::int32_t seed, std::vector<std::uint8_t>& removed) {
  std::vector<std::int32_t> stack{seed};
  while (!stack.empty()) {
    const std::int32_t t = stack.back();
    stack.pop_back();
    if (removed[t] != 0) continue;
    removed[t] = 1;
    for (std::int32_t e = 3 * t; e < 3 * t + 3; ++e)
      if (!tri.constrained(e)) stack.push_back(tri.twin(e) / 3);
  }
}

}  // namespace

std::vector<std::int32_t> crossing_depth(const Triangulation& tri, const std::function<bool(std::int32_t)>& counts) {
  const auto slots = static_cast<std::int32_t>(tri.slot_count());
  std::vector<std::int32_t> depth(slots, std::numeric_limits<std::int32_t>::max());
  std::deque<std::int32_t> queue;
  for (std::int32_t t = 0; t < slots; ++t)
    if (tri.ghost(t)) {
      depth[t] = 0;
      queue.push_back(t);
    }
  while (!queue.empty()) {  // a 0-1 breadth-first search: crossing a counted segment costs 1
    const std::int32_t t = queue.front();
    queue.pop_front();
    for (std::int32_t e = 3 * t; e < 3 * t + 3; ++e) {
      const std::int32_t u = tri.twin(e) / 3;
      const std::int32_t step = tri.constrained(e) && counts(e) ? 1 : 0;
      if (depth[t] + step >= depth[u]) continue;
      depth[u] = depth[t] + step;
      step == 0 ? queue.push_front(u) : queue.push_back(u);
    }
  }
  return depth;
}

Triangulation triangulate_graph(const TriangleMesh2D& graph, bool split_crossings) {
  check_graph(graph);
  const auto n = graph.point_count();
  std::vector<Vec2> points(n);
  for (std::size_t i = 0; i < n; ++i) points[i] = graph.point(i);
  Triangulation tri(points);
  if (tri.report().collinear)
    throw std::invalid_argument(n < 3 ? "fewer than 3 points: no triangle"
                                      : "every point lies on one line: no triangle");
  tri.split_crossings(split_crossings);
  for (std::size_t s = 0; s < graph.segment_count(); ++s)
    tri.insert_segment(graph.segments[2 * s], graph.segments[2 * s + 1], s);
  return tri;
}

std::vector<std::uint8_t> region_triangles(const Triangulation& tri, const TriangleMesh2D& graph, Region region,
                                           TriangulateReport& report) {
  const auto slots = static_cast<std::int32_t>(tri.slot_count());
  const auto depth =
      region == Region::parity ? crossing_depth(tri, [](std::int32_t) { return true; }) : std::vector<std::int32_t>{};
  std::vector<std::uint8_t> hole(slots, 0);
  report.stray_holes = 0;
  report.seeds_on_segments = 0;
  for (std::size_t h = 0; 2 * h + 1 < graph.holes.size(); ++h) {
    const Vec2 seed{graph.holes[2 * h], graph.holes[2 * h + 1]};
    const std::int32_t t = tri.find(seed);
    if (t == Triangulation::kNone) {
      ++report.stray_holes;
      continue;
    }
    // A seed on a segment would carve one side or the other, as the walk happened to arrive.
    bool on_segment = false;
    for (std::int32_t e = 3 * t; e < 3 * t + 3; ++e)
      on_segment =
          on_segment || (tri.constrained(e) &&
                         orient2d(tri.point(tri.vertex(e)), tri.point(tri.vertex(Triangulation::next(e))), seed) == 0);
    if (on_segment) {
      ++report.seeds_on_segments;
      continue;
    }
    carve_hole(tri, t, hole);
  }
  std::vector<std::uint8_t> kept(slots, 0);
  for (std::int32_t t = 0; t < slots; ++t)
    kept[t] = !tri.ghost(t) && hole[t] == 0 && (region == Region::hull || depth[t] % 2 == 1) ? 1 : 0;
  return kept;
}

TriangleMesh2D extract_mesh(const Triangulation& tri, const TriangleMesh2D& graph,
                            const std::vector<std::uint8_t>& kept, const std::vector<NamedArray>& point_data,
                            TriangulateReport& report) {
  const auto n = tri.point_count();
  const auto slots = static_cast<std::int32_t>(tri.slot_count());
  TriangleMesh2D mesh;
  mesh.crs = graph.crs;
  std::vector<std::int32_t> new_id(n, -1);
  report.carved = 0;
  for (std::int32_t t = 0; t < slots; ++t) {
    if (kept[t] == 0) {
      report.carved += tri.ghost(t) ? 0 : 1;
      continue;
    }
    for (std::int32_t e = 3 * t; e < 3 * t + 3; ++e) new_id[tri.vertex(e)] = 0;
  }
  std::int32_t next_id = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (new_id[i] == 0) {
      new_id[i] = next_id++;
      const Vec2& p = tri.point(static_cast<std::int32_t>(i));
      mesh.points.insert(mesh.points.end(), {p[0], p[1]});
    }
  report.unused_points = n - static_cast<std::size_t>(next_id);
  for (const auto& array : point_data) {
    NamedArray out{array.name, array.components, {}};
    const auto k = static_cast<std::size_t>(array.components);
    for (std::size_t i = 0; i < n; ++i)
      if (new_id[i] >= 0)
        out.values.insert(out.values.end(), array.values.begin() + static_cast<std::ptrdiff_t>(i * k),
                          array.values.begin() + static_cast<std::ptrdiff_t>((i + 1) * k));
    mesh.point_data.push_back(std::move(out));
  }
  for (std::int32_t t = 0; t < slots; ++t) {
    if (kept[t] == 0) continue;
    for (std::int32_t e = 3 * t; e < 3 * t + 3; ++e) {
      mesh.triangles.push_back(new_id[tri.vertex(e)]);
      const std::int32_t f = tri.twin(e);
      if (tri.constrained(e) && (e < f || kept[f / 3] == 0)) {
        mesh.segments.insert(mesh.segments.end(), {new_id[tri.vertex(e)], new_id[tri.vertex(Triangulation::next(e))]});
        const auto s = static_cast<std::size_t>(tri.segment(e));
        mesh.segment_labels.push_back(graph.segment_labels.empty() ? 0 : graph.segment_labels[s]);
      }
    }
  }
  return mesh;
}

TriangleMesh2D triangulate(const TriangleMesh2D& graph, Region region, TriangulateReport& report) {
  const Triangulation tri = triangulate_graph(graph);
  report = {};
  report.insertion = tri.report();
  return extract_mesh(tri, graph, region_triangles(tri, graph, region, report), graph.point_data, report);
}

}  // namespace basinmesh::delaunay
