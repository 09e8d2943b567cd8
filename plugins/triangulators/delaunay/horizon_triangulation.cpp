#include "horizon_triangulation.hpp"

#include "planar_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace basinmesh::delaunay {

namespace {

double distance(const Vec2& a, const Vec2& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]));
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], length2 = dx * dx + dy * dy;
  const double t = length2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2, 0.0, 1.0) : 0.0;
  return distance(p, {a[0] + t * dx, a[1] + t * dy});
}

// z at p, linear in the triangle of `tri` holding it (z per point id); NaN outside.
double height_at(const Triangulation& tri, const std::vector<double>& z, const Vec2& p) {
  const std::int32_t t = tri.find(p);
  if (t == Triangulation::kNone) return std::nan("");
  const std::int32_t ids[3] = {tri.vertex(3 * t), tri.vertex(3 * t + 1), tri.vertex(3 * t + 2)};
  const auto w = barycentric(tri.point(ids[0]), tri.point(ids[1]), tri.point(ids[2]), p);
  return w[0] * z[ids[0]] + w[1] * z[ids[1]] + w[2] * z[ids[2]];
}

struct Rings {
  TriangleMesh2D graph;   // nodes, then polygon vertices; border segments, then polygons'
  std::vector<double> z;  // per point
  std::size_t nodes = 0;  // the horizon's
  std::size_t border_segments = 0;
  std::vector<std::string> owner;  // per polygon segment: the polygon's name
  struct Polygon {
    std::vector<Vec2> ring;
    Vec2 lo, hi;  // its bounding box
  };
  std::vector<Polygon> polygons;
};

// Rebuilds `rings` keeping the horizon nodes `keep` says (every polygon vertex is kept).
Rings with_nodes(const Rings& all, const std::vector<std::uint8_t>& keep) {
  Rings out;
  out.polygons = all.polygons;
  std::vector<std::int32_t> id(all.graph.point_count(), -1);
  for (std::size_t i = 0; i < all.graph.point_count(); ++i)
    if (i >= all.nodes || keep[i] != 0) {
      id[i] = static_cast<std::int32_t>(out.graph.point_count());
      out.graph.points.insert(out.graph.points.end(), {all.graph.points[2 * i], all.graph.points[2 * i + 1]});
      out.z.push_back(all.z[i]);
      out.nodes += i < all.nodes ? 1 : 0;
    }
  for (std::size_t s = 0; s < all.graph.segment_count(); ++s) {
    const auto a = id[all.graph.segments[2 * s]], b = id[all.graph.segments[2 * s + 1]];
    out.graph.segments.insert(out.graph.segments.end(), {a, b});
    if (s < all.border_segments) {
      ++out.border_segments;
    } else {
      out.owner.push_back(all.owner[s - all.border_segments]);
    }
  }
  return out;
}

Triangulation triangulate_rings(const Rings& rings, const std::string& horizon) {
  try {
    return triangulate_graph(rings.graph, true);
  } catch (const SegmentsCross& e) {
    const auto name = [&](std::size_t s) {
      return s < rings.border_segments ? "the border of horizon " + horizon
                                       : "polygon " + rings.owner[s - rings.border_segments];
    };
    throw std::invalid_argument(name(e.segment) + " crosses " + name(e.other) + ": " + e.what());
  }
}

// Per slot: inside the horizon's border (an odd number of border segments from outside) and in no
// polygon.
std::vector<std::uint8_t> horizon_region(const Triangulation& tri, const Rings& rings) {
  const auto slots = static_cast<std::int32_t>(tri.slot_count());
  const auto depth = crossing_depth(tri, [&](std::int32_t e) {
    return static_cast<std::size_t>(tri.segment(e)) < rings.border_segments;  // the border's segments only
  });
  // In a polygon: its centroid is, by the even-odd rule (a self-crossing polygon's twisted loop is not),
  // checked against the polygons whose bounding box holds it. Polygon edges are edges of the
  // triangulation, so a triangle is wholly in or out.
  std::vector<std::uint8_t> hole(slots, 0);
  for (std::int32_t t = 0; t < slots; ++t) {
    if (tri.ghost(t) || depth[t] % 2 == 0) continue;
    const Vec2 &a = tri.point(tri.vertex(3 * t)), &b = tri.point(tri.vertex(3 * t + 1)),
               &c = tri.point(tri.vertex(3 * t + 2));
    const Vec2 g{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3};
    for (const auto& polygon : rings.polygons) {
      if (g[0] < polygon.lo[0] || g[0] > polygon.hi[0] || g[1] < polygon.lo[1] || g[1] > polygon.hi[1]) continue;
      bool in = false;
      for (std::size_t k = 0, j = polygon.ring.size() - 1; k < polygon.ring.size(); j = k++) {
        const Vec2 &p = polygon.ring[k], &q = polygon.ring[j];
        if ((p[1] > g[1]) != (q[1] > g[1]) && g[0] < (q[0] - p[0]) * (g[1] - p[1]) / (q[1] - p[1]) + p[0]) in = !in;
      }
      if (in) {
        hole[t] = 1;
        break;
      }
    }
  }
  std::vector<std::uint8_t> kept(slots, 0);
  for (std::int32_t t = 0; t < slots; ++t) kept[t] = !tri.ghost(t) && depth[t] % 2 == 1 && hole[t] == 0 ? 1 : 0;
  return kept;
}

}  // namespace

void triangulate_horizon(Surface& horizon, const PolylineSet& polygons, double clearance,
                         HorizonTriangulationReport& report) {
  report = {};
  const TriMesh& mesh = horizon.mesh;
  Rings all;
  all.nodes = mesh.n_vertices();
  std::vector<double> spacing(all.nodes, 0);
  for (const auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    all.graph.points.insert(all.graph.points.end(), {p[0], p[1]});
    all.z.push_back(p[2]);
    double sum = 0;
    int count = 0;
    for (const auto w : mesh.vv_range(v)) {
      const auto q = mesh.point(w);
      sum += std::hypot(q[0] - p[0], q[1] - p[1]);
      ++count;
    }
    spacing[v.idx()] = count > 0 ? sum / count : 0;
  }
  if (all.nodes < 3) throw std::invalid_argument("horizon " + horizon.name + " has fewer than 3 nodes");
  std::vector<double> sorted_spacing = spacing;
  std::nth_element(sorted_spacing.begin(), sorted_spacing.begin() + sorted_spacing.size() / 2, sorted_spacing.end());
  const double typical_spacing = std::max(sorted_spacing[sorted_spacing.size() / 2], 1e-300);
  for (const auto h : mesh.halfedges())
    if (mesh.is_boundary(h))
      all.graph.segments.insert(all.graph.segments.end(),
                                {mesh.from_vertex_handle(h).idx(), mesh.to_vertex_handle(h).idx()});
  all.border_segments = all.graph.segment_count();

  // The polygons' points take the horizon's z, linear in its own triangles.
  std::vector<std::int32_t> faces;
  for (const auto f : mesh.faces())
    for (const auto v : mesh.fv_range(f)) faces.push_back(v.idx());
  const std::vector<double> node_xy(all.graph.points.begin(), all.graph.points.end());  // all.graph grows below
  const std::vector<double> node_z = all.z;
  const PlanarLocator on_horizon(node_xy, faces);
  const auto horizon_z = [&](const Vec2& p) { return on_horizon.interpolate(p, node_z); };
  for (const auto& line : polygons.lines) {
    // Closed by its flag, or by ending where it starts (as RMS and xtgeo write polygons).
    auto points = line.points;
    const bool ends_at_start =
        points.size() > 1 && points.front()[0] == points.back()[0] && points.front()[1] == points.back()[1];
    if (!line.closed && !ends_at_start) {
      ++report.skipped_open;
      continue;
    }
    if (ends_at_start) points.pop_back();
    if (points.size() < 3) continue;
    // Edges longer than the nodes' spacing get points along them: a long edge beside the nodes
    // would make slivers of every triangle on it.
    std::vector<Vec3> dense;
    std::vector<std::size_t> edge_of;  // per dense point: the polygon edge it starts or lies on
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Vec3 &a = points[k], &b = points[(k + 1) % points.size()];
      const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
      const auto pieces = static_cast<int>(std::min(1e6, std::ceil(length / typical_spacing)));
      for (int m = 0; m < std::max(1, pieces); ++m) {
        const double f = static_cast<double>(m) / std::max(1, pieces);
        dense.push_back({a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])});
        edge_of.push_back(m == 0 ? k : points.size() + k);  // its vertex k, or a point inside edge k
      }
    }
    const std::size_t points_before = points.size();
    points = std::move(dense);
    auto& polygon = all.polygons.emplace_back();
    polygon.lo = {points[0][0], points[0][1]};
    polygon.hi = polygon.lo;
    for (const auto& p : points) {
      polygon.ring.push_back({p[0], p[1]});
      for (int k = 0; k < 2; ++k) {
        polygon.lo[k] = std::min(polygon.lo[k], p[k]);
        polygon.hi[k] = std::max(polygon.hi[k], p[k]);
      }
    }
    const std::string name = line.name.empty() ? std::to_string(report.polygons + report.skipped_open) : line.name;
    ++report.polygons;
    const auto first = static_cast<std::int32_t>(all.graph.point_count());
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Vec2 p{points[k][0], points[k][1]};
      const double z = horizon_z(p);
      if (std::isnan(z)) {
        const std::size_t at = edge_of[k];
        throw std::invalid_argument("polygon " + name + ": " +
                                    (at < points_before
                                         ? "vertex " + std::to_string(at)
                                         : "its edge from vertex " + std::to_string(at - points_before)) +
                                    " lies outside horizon " + horizon.name);
      }
      report.max_polygon_z_offset = std::max(report.max_polygon_z_offset, std::abs(points[k][2] - z));
      all.graph.points.insert(all.graph.points.end(), {p[0], p[1]});
      all.z.push_back(z);
      const auto count = static_cast<std::int32_t>(points.size());
      all.graph.segments.insert(all.graph.segments.end(), {first + static_cast<std::int32_t>(k),
                                                           first + (static_cast<std::int32_t>(k) + 1) % count});
      all.owner.push_back(name);
    }
  }

  // Nodes beside a polygon edge (opposite it in a triangle) nearer than the clearance are dropped.
  const Triangulation first = triangulate_rings(all, horizon.name);
  std::vector<std::uint8_t> keep(all.nodes, 1);
  std::vector<std::uint8_t> on_border(all.nodes, 0);  // never dropped: the border loops stay closed
  for (const auto v : mesh.vertices()) on_border[v.idx()] = mesh.is_boundary(v) ? 1 : 0;
  for (std::int32_t e = 0; e < static_cast<std::int32_t>(3 * first.slot_count()); ++e) {
    if (!first.constrained(e) || static_cast<std::size_t>(first.segment(e)) < all.border_segments) continue;
    const std::int32_t c = first.vertex(Triangulation::prev(e));
    if (c == Triangulation::kInfinite || static_cast<std::size_t>(c) >= all.nodes || on_border[c] != 0) continue;
    const Vec2 &a = first.point(first.vertex(e)), &b = first.point(first.vertex(Triangulation::next(e)));
    if (distance_to_segment(first.point(c), a, b) < clearance * spacing[c]) keep[c] = 0;
  }
  const Rings rings = with_nodes(all, keep);
  report.nodes_dropped = all.nodes - rings.nodes;

  const Triangulation tri = triangulate_rings(rings, horizon.name);
  report.triangulation.insertion = tri.report();
  const auto kept = horizon_region(tri, rings);
  std::vector<double> z = rings.z;  // and the points where polygons cross, on the horizon too
  for (auto i = static_cast<std::int32_t>(z.size()); i < static_cast<std::int32_t>(tri.point_count()); ++i)
    z.push_back(horizon_z(tri.point(i)));
  const auto plan = extract_mesh(tri, rings.graph, kept, {NamedArray{"z", 1, z}}, report.triangulation);
  report.nodes_in_holes = report.triangulation.unused_points;

  // How far the dropped nodes are from the new surface.
  for (std::size_t i = 0; i < all.nodes; ++i) {
    if (keep[i] != 0) continue;
    const Vec2 p = all.graph.point(i);
    const std::int32_t t = tri.find(p);
    if (t == Triangulation::kNone || kept[t] == 0) continue;
    report.max_vertical_distance = std::max(report.max_vertical_distance, std::abs(height_at(tri, z, p) - all.z[i]));
  }

  TriMesh out;
  const auto& heights = plan.point_data[0].values;
  std::vector<OpenMesh::VertexHandle> vertex(plan.point_count());
  for (std::size_t i = 0; i < plan.point_count(); ++i)
    vertex[i] = out.add_vertex({plan.points[2 * i], plan.points[2 * i + 1], heights[i]});
  double smallest = 90;
  for (std::size_t t = 0; t < plan.triangle_count(); ++t) {
    const std::int32_t* v = &plan.triangles[3 * t];
    out.add_face(vertex[v[0]], vertex[v[1]], vertex[v[2]]);
    for (int k = 0; k < 3; ++k) {
      const Vec2 a = plan.point(v[k]), b = plan.point(v[(k + 1) % 3]), c = plan.point(v[(k + 2) % 3]);
      const double ux = b[0] - a[0], uy = b[1] - a[1], wx = c[0] - a[0], wy = c[1] - a[1];
      smallest =
          std::min(smallest, std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy) * 180 / std::numbers::pi);
    }
  }
  report.min_angle = smallest;
  horizon.mesh = out;
  horizon.face_part.assign(horizon.mesh.n_faces(), 0);
  horizon.edge_tag.assign(horizon.mesh.n_edges(), BorderTag{});
  horizon.vertex_arrays.clear();
}

}  // namespace basinmesh::delaunay
