#include "metric_remesh.hpp"

#include "exact_predicates.hpp"
#include "planar_locator.hpp"
#include "spatial_sort.hpp"
#include "triangulate.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace basinmesh::adaptation {

using delaunay::Triangulation;

namespace {

// The metric anywhere: linear in the triangles of the background points' Delaunay triangulation.
class MetricField {
 public:
  MetricField(const TriangleMesh2D& background, const std::vector<Metric>& metric)
      : metric_(metric), tri_(points_of(background)) {}

  [[nodiscard]] Metric at(const Vec2& p) const {
    const std::int32_t t = tri_.find(p);
    if (t == Triangulation::kNone) return nearest(p);
    const std::int32_t ids[3] = {tri_.vertex(3 * t), tri_.vertex(3 * t + 1), tri_.vertex(3 * t + 2)};
    const auto w = delaunay::barycentric(tri_.point(ids[0]), tri_.point(ids[1]), tri_.point(ids[2]), p);
    return metric_[ids[0]] * w[0] + metric_[ids[1]] * w[1] + metric_[ids[2]] * w[2];
  }

 private:
  static std::vector<Vec2> points_of(const TriangleMesh2D& mesh) {
    std::vector<Vec2> points(mesh.point_count());
    for (std::size_t i = 0; i < points.size(); ++i) points[i] = mesh.point(i);
    return points;
  }
  [[nodiscard]] Metric nearest(const Vec2& p) const {  // just outside the hull, by rounding
    std::size_t best = 0;
    double best_d = INFINITY;
    for (std::size_t i = 0; i < metric_.size(); ++i) {
      const Vec2& q = tri_.point(static_cast<std::int32_t>(i));
      const double d = std::hypot(q[0] - p[0], q[1] - p[1]);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return metric_[best];
  }
  const std::vector<Metric>& metric_;
  Triangulation tri_;
};

double metric_length(const MetricField& field, const Vec2& a, const Vec2& b) {
  // Simpson's rule over the segment with the metric's square-root length.
  const Vec2 m{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  return (field.at(a).length(dx, dy) + 4 * field.at(m).length(dx, dy) + field.at(b).length(dx, dy)) / 6;
}

// The boundary divided anew: its segments chained from corner to corner, each chain cut into pieces
// of metric length about 1. Returns the graph of the new boundary.
TriangleMesh2D new_boundary(const TriangleMesh2D& background, const MetricField& field) {
  const auto n = background.point_count();
  std::vector<std::vector<std::size_t>> at(n);  // segments at each point
  for (std::size_t s = 0; s < background.segment_count(); ++s)
    for (int k = 0; k < 2; ++k) at[background.segments[2 * s + k]].push_back(s);
  const auto label = [&](std::size_t s) {
    return background.segment_labels.empty() ? 0 : background.segment_labels[s];
  };
  std::vector<std::uint8_t> corner(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    if (at[v].empty()) continue;
    if (at[v].size() != 2 || label(at[v][0]) != label(at[v][1])) {
      corner[v] = 1;
      continue;
    }
    // The turn between the two segments: a corner above 20 degrees.
    const auto other = [&](std::size_t s) {
      return background.segments[2 * s] == static_cast<std::int32_t>(v) ? background.segments[2 * s + 1]
                                                                        : background.segments[2 * s];
    };
    const Vec2 p = background.point(v), a = background.point(other(at[v][0])), b = background.point(other(at[v][1]));
    const double ux = p[0] - a[0], uy = p[1] - a[1], wx = b[0] - p[0], wy = b[1] - p[1];
    const double turn = std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy);
    corner[v] = turn > 20 * M_PI / 180 ? 1 : 0;
  }
  TriangleMesh2D graph;
  std::map<std::int32_t, std::int32_t> kept_corner;  // background corner -> new point
  const auto point_id = [&](std::int32_t v) {
    const auto [it, added] = kept_corner.emplace(v, static_cast<std::int32_t>(graph.point_count()));
    if (added) graph.points.insert(graph.points.end(), {background.point(v)[0], background.point(v)[1]});
    return it->second;
  };
  std::vector<std::uint8_t> used(background.segment_count(), 0);
  for (std::size_t start = 0; start < background.segment_count(); ++start) {
    if (used[start] != 0) continue;
    // Walk back to a corner (or round a loop without one), then forward along the chain.
    std::size_t s = start;
    std::int32_t from = background.segments[2 * s];
    for (std::size_t guard = 0; corner[from] == 0 && guard < background.segment_count(); ++guard) {
      const std::size_t previous = at[from][0] == s ? at[from][1] : at[from][0];
      from = background.segments[2 * previous] == from ? background.segments[2 * previous + 1]
                                                       : background.segments[2 * previous];
      s = previous;
      if (s == start) break;
    }
    std::vector<Vec2> chain{background.point(from)};
    const std::int32_t first = from;
    const std::int32_t chain_label = label(s);
    std::int32_t v = from;
    for (;;) {
      used[s] = 1;
      v = background.segments[2 * s] == v ? background.segments[2 * s + 1] : background.segments[2 * s];
      chain.push_back(background.point(v));
      if (corner[v] != 0 || v == first) break;
      const std::size_t next = at[v][0] == s ? at[v][1] : at[v][0];
      if (used[next] != 0) break;
      s = next;
    }
    // Cumulative metric length along the chain, then points at every unit.
    std::vector<double> length{0};
    for (std::size_t k = 1; k < chain.size(); ++k)
      length.push_back(length.back() + metric_length(field, chain[k - 1], chain[k]));
    const auto pieces = std::max<std::size_t>(corner[first] != 0 || v != first ? 1 : 3, std::lround(length.back()));
    std::int32_t previous = corner[first] != 0 ? point_id(first) : -1;
    const std::int32_t loop_start = previous >= 0 ? previous : static_cast<std::int32_t>(graph.point_count());
    if (previous < 0) {  // a loop without a corner: its first point is new too
      graph.points.insert(graph.points.end(), {chain[0][0], chain[0][1]});
      previous = loop_start;
    }
    std::size_t k = 1;
    for (std::size_t j = 1; j < pieces; ++j) {
      const double target = length.back() * static_cast<double>(j) / static_cast<double>(pieces);
      while (length[k] < target) ++k;
      const double f = (target - length[k - 1]) / std::max(length[k] - length[k - 1], 1e-300);
      const auto id = static_cast<std::int32_t>(graph.point_count());
      graph.points.insert(graph.points.end(), {chain[k - 1][0] + f * (chain[k][0] - chain[k - 1][0]),
                                               chain[k - 1][1] + f * (chain[k][1] - chain[k - 1][1])});
      graph.segments.insert(graph.segments.end(), {previous, id});
      graph.segment_labels.push_back(chain_label);
      previous = id;
    }
    const std::int32_t end = corner[v] != 0 ? point_id(v) : loop_start;
    graph.segments.insert(graph.segments.end(), {previous, end});
    graph.segment_labels.push_back(chain_label);
  }
  return graph;
}

// The mean metric's upper Cholesky factor applied to p: lengths in the metric become Euclidean.
Vec2 mapped(const Metric& m, const Vec2& p) {
  const double l11 = std::sqrt(m.a), l21 = m.b / l11, l22 = std::sqrt(std::max(m.c - l21 * l21, 0.0));
  return {l11 * p[0] + l21 * p[1], l22 * p[1]};
}

}  // namespace

TriangleMesh2D remesh_in_metric(const TriangleMesh2D& background, const std::vector<Metric>& metric,
                                RemeshReport& report) {
  report = {};
  const MetricField field(background, metric);
  const TriangleMesh2D boundary = new_boundary(background, field);
  report.boundary_points = boundary.point_count();
  Triangulation tri = delaunay::triangulate_graph(boundary);
  delaunay::TriangulateReport carving;
  std::vector<Metric> at;  // per point of tri
  for (std::size_t i = 0; i < tri.point_count(); ++i) at.push_back(field.at(tri.point(static_cast<std::int32_t>(i))));

  // Swaps edges to the Delaunay property of the metric, each quadrilateral mapped by the mean of its corners'.
  const auto swap_sweeps = [&](int sweeps) {
    for (int sweep = 0; sweep < sweeps; ++sweep) {
      const auto kept = delaunay::region_triangles(tri, boundary, delaunay::Region::parity, carving);
      std::size_t swaps = 0;
      for (std::int32_t e = 0; e < static_cast<std::int32_t>(3 * tri.slot_count()); ++e) {
        const std::int32_t f = tri.twin(e);
        if (f < e || kept[e / 3] == 0 || kept[f / 3] == 0 || tri.constrained(e)) continue;
        const std::int32_t a = tri.vertex(e), b = tri.vertex(Triangulation::next(e)),
                           c = tri.vertex(Triangulation::prev(e)), d = tri.vertex(Triangulation::prev(f));
        const Metric m = (at[a] + at[b] + at[c] + at[d]) * 0.25;
        if (delaunay::incircle(mapped(m, tri.point(a)), mapped(m, tri.point(b)), mapped(m, tri.point(c)),
                               mapped(m, tri.point(d))) > 0 &&
            tri.flip_if_convex(e))
          ++swaps;
      }
      report.swaps += swaps;
      if (swaps == 0) return;
    }
  };

  std::vector<Vec2> points;
  for (int pass = 0; pass < 60; ++pass) {
    const auto kept = delaunay::region_triangles(tri, boundary, delaunay::Region::parity, carving);
    points.clear();
    for (std::int32_t e = 0; e < static_cast<std::int32_t>(3 * tri.slot_count()); ++e) {
      const std::int32_t f = tri.twin(e);
      if (kept[e / 3] == 0 || tri.constrained(e) || (kept[f / 3] != 0 && f < e)) continue;
      const std::int32_t a = tri.vertex(e), b = tri.vertex(Triangulation::next(e));
      const Vec2 &pa = tri.point(a), &pb = tri.point(b);
      const double dx = pb[0] - pa[0], dy = pb[1] - pa[1];
      if ((at[a].length(dx, dy) + at[b].length(dx, dy)) / 2 > std::sqrt(2.0))
        points.push_back({(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2});
    }
    std::size_t inserted = 0;
    for (const std::int32_t k : delaunay::insertion_order(points)) {
      const Vec2& p = points[k];
      const std::int32_t t = tri.find(p);
      if (t == Triangulation::kNone) continue;
      const Metric m = field.at(p);
      bool crowded = false;
      for (std::int32_t e = 3 * t; e < 3 * t + 3 && !crowded; ++e) {
        const Vec2& q = tri.point(tri.vertex(e));
        crowded = m.length(q[0] - p[0], q[1] - p[1]) < std::sqrt(0.5);
      }
      if (crowded || tri.insert_point(p) == Triangulation::kNone) continue;  // kNone: on a segment
      at.resize(tri.point_count(), m);
      ++inserted;
    }
    report.midpoints += inserted;
    // Insertion made the new edges Delaunay in the plane: back to the metric's before the next pass.
    swap_sweeps(4);
    if (inserted * 1000 < tri.point_count()) break;
  }
  swap_sweeps(16);

  const auto kept = delaunay::region_triangles(tri, boundary, delaunay::Region::parity, carving);
  return delaunay::extract_mesh(tri, boundary, kept, {}, carving);
}

}  // namespace basinmesh::adaptation
