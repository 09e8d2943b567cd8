// Point insertion: location by a stochastic visibility walk, splits, Lawson flips.
#include "triangulation.hpp"

#include "exact_predicates.hpp"
#include "spatial_sort.hpp"

#include <cstring>
#include <numeric>

namespace basinmesh::delaunay {

namespace {

// p strictly inside segment a-b, given that the three are collinear (exact: comparisons only).
bool strictly_between(const Vec2& a, const Vec2& b, const Vec2& p) {
  const int k = a[0] != b[0] ? 0 : 1;
  return (a[k] < p[k] && p[k] < b[k]) || (b[k] < p[k] && p[k] < a[k]);
}

}  // namespace

Triangulation::Triangulation(std::span<const Vec2> points)
    : order_(insertion_order(points)),
      rank_(points.size()),
      merged_(points.size()),
      vertex_edge_(points.size(), kNone) {
  // Vertices are numbered in insertion order, so that the points and triangles a walk and its flips
  // touch lie close together in memory.
  const auto n = static_cast<std::int32_t>(points.size());
  points_.resize(points.size());
  for (std::int32_t k = 0; k < n; ++k) {
    points_[k] = points[order_[k]];
    rank_[order_[k]] = k;
  }
  std::iota(merged_.begin(), merged_.end(), 0);
  // A first triangle: two distinct points, then the first one off their line.
  std::int32_t second = 1;
  for (; second < n && points_[second] == points_[0]; ++second) merge(second, 0);
  std::int32_t third = second + 1;
  while (third < n && orient2d(points_[0], points_[second], points_[third]) == 0.0) ++third;
  if (third >= n) {
    report_.collinear = true;
    return;
  }
  std::int32_t a = 0, b = second, c = third;
  if (orient2d(points_[a], points_[b], points_[c]) < 0) std::swap(b, c);
  slots_.reserve(12 * points_.size());  // 2n - 2 triangles, ghosts included
  stack_.reserve(64);
  const std::int32_t t = add_triangle(a, b, c);
  const std::int32_t gab = add_triangle(b, a, kInfinite);
  const std::int32_t gbc = add_triangle(c, b, kInfinite);
  const std::int32_t gca = add_triangle(a, c, kInfinite);
  link(3 * t, 3 * gab);
  link(3 * t + 1, 3 * gbc);
  link(3 * t + 2, 3 * gca);
  link(3 * gab + 1, 3 * gca + 2);  // a to infinity, infinity to a
  link(3 * gab + 2, 3 * gbc + 1);  // infinity to b, b to infinity
  link(3 * gca + 1, 3 * gbc + 2);  // c to infinity, infinity to c
  last_ = t;
  for (std::int32_t k = second + 1; k < n; ++k)
    if (k != third && merged_[k] == k) insert(k, locate(points_[k], last_));
}

void Triangulation::set_triangle(std::int32_t t, std::int32_t a, std::int32_t b, std::int32_t c) {
  const std::int32_t ids[3] = {a, b, c};
  for (std::int32_t i = 0; i < 3; ++i) {
    vertex_at(3 * t + i) = ids[i];
    if (ids[i] != kInfinite) vertex_edge_[ids[i]] = 3 * t + i;
  }
}

std::int32_t Triangulation::add_triangle(std::int32_t a, std::int32_t b, std::int32_t c) {
  const auto t = static_cast<std::int32_t>(slots_.size() / 6);
  slots_.insert(slots_.end(), {a, b, c, kNone, kNone, kNone});
  if (!segments_.empty()) segments_.resize(segments_.size() + 3, kNone);
  set_triangle(t, a, b, c);
  return t;
}

Triangulation::Location Triangulation::locate(const Vec2& p, std::int32_t start) const {
  std::int32_t t = start;
  if (ghost(t))
    for (std::int32_t i = 0; i < 3; ++i)
      if (vertex_at(3 * t + i) != kInfinite && vertex_at(3 * t + next(i)) != kInfinite) {
        t = twin_at(3 * t + i) / 3;  // across the ghost's hull edge: a real triangle
        break;
      }
  // Edges in a random order (a walk that always tried them in one order could cycle), drawn from a
  // generator seeded by the point itself: the same walk every run, and no state shared between calls.
  std::uint64_t bits[2];
  std::memcpy(bits, p.data(), sizeof bits);
  auto seed = static_cast<std::uint32_t>(((bits[0] * 0x9E3779B97F4A7C15ULL) ^ (bits[1] * 0xC2B2AE3D27D4EB4FULL)) >> 32);
  for (;;) {
    seed = seed * 1103515245U + 12345U;
    const auto r = static_cast<std::int32_t>((seed >> 16) % 3);
    double o[3];
    bool moved = false;
    for (std::int32_t k = 0; k < 3 && !moved; ++k) {
      const std::int32_t i = (r + k) % 3, e = 3 * t + i;
      o[i] = orient2d(points_[vertex_at(e)], points_[vertex_at(next(e))], p);
      if (o[i] < 0) {
        t = twin_at(e) / 3;
        moved = true;
      }
    }
    if (moved) {
      if (ghost(t)) return {Where::outside, 3 * t};
      continue;
    }
    const int zeros = (o[0] == 0.0) + (o[1] == 0.0) + (o[2] == 0.0);
    if (zeros == 0) return {Where::inside, 3 * t};
    for (std::int32_t i = 0; i < 3; ++i)
      if (o[i] == 0.0) {
        if (zeros == 1) return {Where::on_edge, 3 * t + i};
        // Two edges through p: it is their common vertex.
        return {Where::on_vertex, o[next(i)] == 0.0 ? 3 * t + next(i) : 3 * t + i};
      }
  }
}

void Triangulation::merge(std::int32_t point, std::int32_t vertex) {
  // The earliest input point of the two is the one that stays: the vertex takes its id.
  if (order_[point] < order_[vertex]) {
    std::swap(order_[point], order_[vertex]);
    rank_[order_[point]] = point;
    rank_[order_[vertex]] = vertex;
  }
  merged_[point] = vertex;
  ++report_.duplicates;
}

std::int32_t Triangulation::find(const Vec2& p) const {
  if (slots_.empty()) return kNone;
  const Location at = locate(p, last_);
  return at.where == Where::outside ? kNone : at.half_edge / 3;
}

bool Triangulation::in_circle(std::int32_t t, const Vec2& p) const {
  for (std::int32_t i = 0; i < 3; ++i)
    if (vertex_at(3 * t + i) == kInfinite) {
      // A ghost: the open half-plane beyond its hull edge a-b, and that edge's inside.
      const Vec2& a = points_[vertex_at(3 * t + next(i))];
      const Vec2& b = points_[vertex_at(3 * t + prev(i))];
      const double o = orient2d(a, b, p);
      return o != 0.0 ? o > 0 : strictly_between(a, b, p);
    }
  return incircle(points_[vertex_at(3 * t)], points_[vertex_at(3 * t + 1)], points_[vertex_at(3 * t + 2)], p) > 0;
}

void Triangulation::insert(std::int32_t point, Location at) {
  switch (at.where) {
    case Where::on_vertex:
      merge(point, vertex_at(at.half_edge));
      return;
    case Where::on_edge:
      split_edge(at.half_edge, point);
      break;
    case Where::inside:
    case Where::outside:
      split_triangle(at.half_edge / 3, point);
      break;
  }
  legalize(point);
}

void Triangulation::split_triangle(std::int32_t t, std::int32_t p) {
  const std::int32_t a = vertex_at(3 * t), b = vertex_at(3 * t + 1), c = vertex_at(3 * t + 2);
  const std::int32_t ab = twin_at(3 * t), bc = twin_at(3 * t + 1), ca = twin_at(3 * t + 2);
  const std::int32_t sbc = segment(3 * t + 1), sca = segment(3 * t + 2);
  set_triangle(t, a, b, p);
  const std::int32_t t1 = add_triangle(b, c, p);
  const std::int32_t t2 = add_triangle(c, a, p);
  link(3 * t, ab);
  link(3 * t1, bc);
  link(3 * t2, ca);
  link(3 * t + 1, 3 * t1 + 2);
  link(3 * t1 + 1, 3 * t2 + 2);
  link(3 * t + 2, 3 * t2 + 1);
  if (!segments_.empty()) {
    segments_[3 * t + 1] = segments_[3 * t + 2] = kNone;
    segments_[3 * t1] = sbc;
    segments_[3 * t2] = sca;
  }
  stack_.push_back(3 * t);
  stack_.push_back(3 * t1);
  stack_.push_back(3 * t2);
  last_ = t;
}

void Triangulation::split_edge(std::int32_t e, std::int32_t p) {
  const std::int32_t f = twin_at(e);
  const std::int32_t t = e / 3, u = f / 3;
  const std::int32_t a = vertex_at(e), b = vertex_at(next(e)), c = vertex_at(prev(e)), d = vertex_at(prev(f));
  const std::int32_t bc = twin_at(next(e)), ca = twin_at(prev(e)), ad = twin_at(next(f)), db = twin_at(prev(f));
  const std::int32_t s = segment(e), sbc = segment(next(e)), sca = segment(prev(e)), sad = segment(next(f)),
                     sdb = segment(prev(f));
  set_triangle(t, c, a, p);
  const std::int32_t t2 = add_triangle(b, c, p);
  set_triangle(u, a, d, p);
  const std::int32_t u2 = add_triangle(d, b, p);
  link(3 * t, ca);
  link(3 * t2, bc);
  link(3 * u, ad);
  link(3 * u2, db);
  link(3 * t + 1, 3 * u + 2);
  link(3 * t + 2, 3 * t2 + 1);
  link(3 * t2 + 2, 3 * u2 + 1);
  link(3 * u + 1, 3 * u2 + 2);
  if (!segments_.empty()) {
    const std::int32_t values[][2] = {{3 * t, sca},        {3 * t + 1, s},  {3 * t + 2, kNone}, {3 * t2, sbc},
                                      {3 * t2 + 1, kNone}, {3 * t2 + 2, s}, {3 * u, sad},       {3 * u + 1, kNone},
                                      {3 * u + 2, s},      {3 * u2, sdb},   {3 * u2 + 1, s},    {3 * u2 + 2, kNone}};
    for (const auto& [h, id] : values) segments_[h] = id;
  }
  stack_.push_back(3 * t);
  stack_.push_back(3 * t2);
  stack_.push_back(3 * u);
  stack_.push_back(3 * u2);
  last_ = t;
}

void Triangulation::flip(std::int32_t e) {
  const std::int32_t f = twin_at(e);
  const std::int32_t t = e / 3, u = f / 3;
  const std::int32_t a = vertex_at(e), b = vertex_at(next(e)), c = vertex_at(prev(e)), d = vertex_at(prev(f));
  const std::int32_t bc = twin_at(next(e)), ca = twin_at(prev(e)), ad = twin_at(next(f)), db = twin_at(prev(f));
  set_triangle(t, c, a, d);
  set_triangle(u, d, b, c);
  if (!segments_.empty()) {
    const std::int32_t sbc = segments_[next(e)], sca = segments_[prev(e)], sad = segments_[next(f)],
                       sdb = segments_[prev(f)];
    segments_[3 * t] = sca;
    segments_[3 * t + 1] = sad;
    segments_[3 * u] = sdb;
    segments_[3 * u + 1] = sbc;
    segments_[3 * t + 2] = segments_[3 * u + 2] = kNone;
  }
  link(3 * t, ca);
  link(3 * t + 1, ad);
  link(3 * u, db);
  link(3 * u + 1, bc);
  link(3 * t + 2, 3 * u + 2);
}

void Triangulation::legalize(std::int32_t p) {
  while (!stack_.empty()) {
    const std::int32_t e = stack_.back();
    stack_.pop_back();
    if (constrained(e) || !in_circle(twin_at(e) / 3, points_[p])) continue;
    // e runs a to b in triangle a b p; after the flip p a d and d b p hold the edges to look at.
    const std::int32_t t = e / 3, u = twin_at(e) / 3;
    flip(e);
    stack_.push_back(3 * t + 1);
    stack_.push_back(3 * u);
  }
}

std::int32_t Triangulation::find_half_edge(std::int32_t from, std::int32_t to) const {
  const std::int32_t start = vertex_edge_[from];
  if (start == kNone) return kNone;
  std::int32_t e = start;
  do {
    if (vertex_at(next(e)) == to) return e;
    e = twin_at(prev(e));
  } while (e != start);
  return kNone;
}

}  // namespace basinmesh::delaunay
