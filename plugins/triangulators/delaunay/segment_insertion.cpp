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
  // The segment goes in piece by piece: to b, or first to where it crosses an earlier segment.
  std::vector<std::int32_t> targets{b};
  while (!targets.empty()) {
    const std::int32_t target = targets.back();
    if (a == target) {
      targets.pop_back();
      continue;
    }
    std::int32_t crossing = kNone;
    const std::int32_t to = crossed_edges(a, target, id, crossed, crossing);
    if (crossing != kNone) {
      targets.push_back(split_at_crossing(a, target, crossing, id));
      continue;
    }
    if (!crossed.empty()) flip_out(a, to, crossed, created);
    const std::int32_t e = find_half_edge(a, to);
    if (e == kNone) throw std::logic_error("triangulators.delaunay: " + describe(id, pa, pb) + " was not inserted");
    if (constrain(e, static_cast<std::int32_t>(id)) && to != target) ++report_.segment_splits;
    restore_delaunay(created);  // the segment's edge now constrained: never flipped
    a = to;
  }
}

std::int32_t Triangulation::split_at_crossing(std::int32_t a, std::int32_t b, std::int32_t x, std::size_t id) {
  // Copies: the point arrays may grow below, and x's slot is rewritten.
  const std::int32_t u = vertex_at(x), w = vertex_at(next(x)), c = vertex_at(prev(x)), d = vertex_at(prev(twin_at(x)));
  const Vec2 pa = points_[a], pb = points_[b], pu = points_[u], pw = points_[w];
  const auto other = static_cast<std::size_t>(segments_[x]);
  const auto crossing_error = [&](const std::string& why) {
    return SegmentsCross(
        describe(id, pa, pb) + " crosses segment " + std::to_string(other) + " at its edge " + span_text(pu, pw) + why,
        id, other);
  };
  if (!split_crossings_)
    throw crossing_error(": segments may meet only at their end points; insert the crossing point into both");
  // Where the lines cross, rounded: it goes in as a point of the crossed edge, so both segments pass it.
  const double ex = pb[0] - pa[0], ey = pb[1] - pa[1], fx = pw[0] - pu[0], fy = pw[1] - pu[1];
  const double t = ((pu[0] - pa[0]) * fy - (pu[1] - pa[1]) * fx) / (ex * fy - ey * fx);
  const Vec2 p{pa[0] + t * ex, pa[1] + t * ey};
  if (p == pu) return u;
  if (p == pw) return w;
  // The four triangles the split makes, c u p, w c p, u d p, d w p, must all turn counter-clockwise.
  const auto turns = [&](std::int32_t i, std::int32_t j) {
    return i == kInfinite || j == kInfinite || orient2d(points_[i], points_[j], p) > 0;
  };
  if (!turns(c, u) || !turns(w, c) || !turns(u, d) || !turns(d, w))
    throw crossing_error(
        ": their crossing point, rounded, falls beside the edge (the segments cross at too flat an angle); insert "
        "it into both");
  const auto v = static_cast<std::int32_t>(points_.size());
  points_.push_back(p);
  order_.push_back(v);
  rank_.push_back(v);
  merged_.push_back(v);
  vertex_edge_.push_back(kNone);
  split_edge(x, v);
  legalize(v);
  ++report_.crossings;
  return v;
}

std::int32_t Triangulation::crossed_edges(std::int32_t a, std::int32_t b, std::size_t id, std::vector<Edge>& crossed,
                                          std::int32_t& crossing) {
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
      crossing = x;
      return kNone;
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
