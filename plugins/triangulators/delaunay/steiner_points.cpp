// Points inserted or moved after the triangulation is built: what refinement and smoothing need.
#include "exact_predicates.hpp"
#include "triangulation.hpp"

namespace basinmesh::delaunay {

std::int32_t Triangulation::insert_point(const Vec2& p, double clearance) {
  const Location at = locate(p, last_);
  if (at.where == Where::on_edge && constrained(at.half_edge)) return kNone;
  if (clearance > 0 && at.where != Where::outside) {
    const std::int32_t t = at.half_edge / 3;
    for (std::int32_t e = 3 * t; e < 3 * t + 3; ++e) {
      const Vec2& q = points_[vertex_at(e)];
      if ((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) < clearance * clearance) return kNone;
    }
  }
  const auto id = static_cast<std::int32_t>(points_.size());
  points_.push_back(p);
  order_.push_back(id);  // a new point's id and vertex number are the same
  rank_.push_back(id);
  merged_.push_back(id);
  vertex_edge_.push_back(kNone);
  insert(id, at);
  return order_[merged_[id]];
}

bool Triangulation::move_point(std::int32_t id, const Vec2& p) {
  const std::int32_t v = merged_[rank_[id]];
  const std::int32_t start = vertex_edge_[v];
  std::vector<Edge> around;
  std::int32_t e = start;
  do {
    const std::int32_t u = vertex_at(next(e)), w = vertex_at(prev(e));
    if (u == kInfinite || w == kInfinite || constrained(e)) return false;
    if (orient2d(p, points_[u], points_[w]) <= 0) return false;
    around.push_back({v, u});
    around.push_back({u, w});
    e = twin_at(prev(e));
  } while (e != start);
  points_[v] = p;
  restore_delaunay(around);
  return true;
}

bool Triangulation::flip_if_convex(std::int32_t e) {
  const std::int32_t f = twin_at(e);
  const std::int32_t a = vertex_at(e), b = vertex_at(next(e)), c = vertex_at(prev(e)), d = vertex_at(prev(f));
  if (constrained(e) || a == kInfinite || b == kInfinite || c == kInfinite || d == kInfinite) return false;
  // Convex: a and b on either side of c-d (c and d are on either side of a-b already).
  if (orient2d(points_[c], points_[d], points_[a]) >= 0 || orient2d(points_[c], points_[d], points_[b]) <= 0)
    return false;
  flip(e);
  return true;
}

}  // namespace basinmesh::delaunay
