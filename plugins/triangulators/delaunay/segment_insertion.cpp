// Segment insertion: the edges a segment crosses are flipped out of its way (Sloan, "A fast algorithm
// for generating constrained Delaunay triangulations", 1993), then the new edges are made Delaunay by
// Lawson flips that never cross a constrained edge.
#include "exact_predicates.hpp"
#include "triangulation.hpp"

#include <deque>
#include <sstream>
#include <stdexcept>

namespace basinmesh::delaunay {

namespace {

int sign(double v) { return (v > 0) - (v < 0); }

// Given that a, b and p are collinear: p lies on the ray from a through b.
bool ahead(const Vec2& a, const Vec2& b, const Vec2& p) {
  const int k = a[0] != b[0] ? 0 : 1;
  return (p[k] > a[k]) == (b[k] > a[k]) && p[k] != a[k];
}

std::string span_text(const Vec2& a, const Vec2& b) {
  std::ostringstream s;
  s.precision(17);
  s << '(' << a[0] << ' ' << a[1] << " to " << b[0] << ' ' << b[1] << ')';
  return s.str();
}

std::string describe(std::size_t id, const Vec2& a, const Vec2& b) {
  return "segment " + std::to_string(id) + ' ' + span_text(a, b);
}

}  // namespace

bool Triangulation::constrain(std::int32_t e, std::int32_t id) {
  if (constrained(e)) {
    ++report_.duplicate_segments;  // the first segment on an edge keeps it
    return false;
  }
  segments_[e] = segments_[twin_at(e)] = id;
  return true;
}

void Triangulation::insert_segment(std::int32_t a, std::int32_t b, std::size_t id) {
  a = merged_[rank_[a]];
  b = merged_[rank_[b]];
  if (a == b || slots_.empty()) {
    ++report_.duplicate_segments;
    return;
  }
  if (segments_.empty()) segments_.assign(slots_.size() / 2, kNone);
  const Vec2 pa = points_[a], pb = points_[b];
  std::vector<Edge> crossed, created;
  while (a != b) {
    const std::int32_t to = crossed_edges(a, b, id, crossed);
    if (!crossed.empty()) flip_out(a, to, crossed, created);
    const std::int32_t e = find_half_edge(a, to);
    if (e == kNone) throw std::logic_error("triangulators.delaunay: " + describe(id, pa, pb) + " was not inserted");
    if (constrain(e, static_cast<std::int32_t>(id)) && to != b) ++report_.segment_splits;
    restore_delaunay(created);  // the segment's edge now constrained: never flipped
    a = to;
  }
}

std::int32_t Triangulation::crossed_edges(std::int32_t a, std::int32_t b, std::size_t id, std::vector<Edge>& crossed) {
  crossed.clear();
  const Vec2 &pa = points_[a], &pb = points_[b];
  // Around a: the vertex on the segment's ray, or the triangle whose far edge it crosses.
  std::int32_t e = vertex_edge_[a];
  const std::int32_t start = e;
  std::int32_t x = kNone;
  do {
    const std::int32_t u = vertex_at(next(e)), w = vertex_at(prev(e));
    if (u != kInfinite) {
      const double ou = orient2d(pa, pb, points_[u]);
      if (ou == 0.0 && ahead(pa, pb, points_[u])) return u;
      if (w != kInfinite && ou < 0 && orient2d(pa, pb, points_[w]) > 0) {
        x = next(e);
        break;
      }
    }
    e = twin_at(prev(e));
  } while (e != start);
  if (x == kNone)
    throw std::logic_error("triangulators.delaunay: no triangle around the start of " + describe(id, pa, pb));
  // Across the triangles the segment passes through, u on its right, w on its left.
  for (;;) {
    if (constrained(x)) {
      const auto other = static_cast<std::size_t>(segments_[x]);
      throw std::invalid_argument(describe(id, pa, pb) + " crosses segment " + std::to_string(other) + " at its edge " +
                                  span_text(points_[vertex_at(x)], points_[vertex_at(next(x))]) +
                                  ": segments may meet only at their end points; insert the crossing point into "
                                  "both");
    }
    crossed.push_back({vertex_at(x), vertex_at(next(x))});
    const std::int32_t h = twin_at(x);
    const std::int32_t q = vertex_at(prev(h));
    if (q == b) return b;
    const double oq = orient2d(pa, pb, points_[q]);
    if (oq == 0.0) return q;  // a point on the segment: it goes in as two
    x = oq < 0 ? prev(h) : next(h);
  }
}

void Triangulation::flip_out(std::int32_t a, std::int32_t to, std::vector<Edge>& crossed, std::vector<Edge>& created) {
  const Vec2 &pa = points_[a], &pt = points_[to];
  std::deque<Edge> queue(crossed.begin(), crossed.end());
  created.clear();
  // Sloan: some crossed edge always has a convex quadrilateral, so each pass over the queue flips one.
  std::size_t stalled = 0;
  while (!queue.empty()) {
    const Edge edge = queue.front();
    queue.pop_front();
    const std::int32_t e = find_half_edge(edge[0], edge[1]);
    const std::int32_t c = vertex_at(prev(e)), d = vertex_at(prev(twin_at(e)));
    const Vec2 &pc = points_[c], &pd = points_[d];
    if (sign(orient2d(pc, pd, points_[edge[0]])) * sign(orient2d(pc, pd, points_[edge[1]])) >= 0) {
      queue.push_back(edge);  // not strictly convex: later
      if (++stalled > queue.size()) throw std::logic_error("triangulators.delaunay: segment insertion stalled");
      continue;
    }
    stalled = 0;
    flip(e);
    const bool crosses =
        c != a && c != to && d != a && d != to && sign(orient2d(pa, pt, pc)) * sign(orient2d(pa, pt, pd)) < 0;
    (crosses ? queue.emplace_back(Edge{c, d}) : created.emplace_back(Edge{c, d}));
  }
}

void Triangulation::restore_delaunay(std::vector<Edge>& edges) {
  while (!edges.empty()) {
    const Edge edge = edges.back();
    edges.pop_back();
    const std::int32_t e = find_half_edge(edge[0], edge[1]);
    if (e == kNone || constrained(e)) continue;
    const std::int32_t f = twin_at(e);
    const std::int32_t c = vertex_at(prev(e)), d = vertex_at(prev(f));
    if (c == kInfinite || d == kInfinite) continue;  // a hull edge
    if (incircle(points_[edge[0]], points_[edge[1]], points_[c], points_[d]) <= 0) continue;
    flip(e);
    edges.insert(edges.end(), {Edge{edge[0], d}, Edge{d, edge[1]}, Edge{edge[1], c}, Edge{c, edge[0]}});
  }
}

}  // namespace basinmesh::delaunay
