#pragma once
// An incremental Delaunay triangulation of planar points, constrained by segments.
//
// Triangles are counter-clockwise vertex triples; half-edge 3t + i runs from vertex i of triangle t to
// vertex i + 1 and knows its twin. The outside of the convex hull is covered by ghost triangles, each a
// hull edge and the vertex at infinity, so insertion outside the hull, on the hull and inside is one
// procedure: split the triangle (or edge) holding the point, then flip every edge whose triangle's
// (generalised) circumcircle holds it (Lawson). Segments go in afterwards by flipping the edges they
// cross (Sloan), then the edges around them are made Delaunay again, constrained edges excepted.
// Every decision is an exact predicate, so the result does not depend on rounding.
#include "huge_page_allocator.hpp"

#include <basinmesh/data/geometry.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace basinmesh::delaunay {

// Two segments that cross: refused, naming them (insert_segment's ids).
struct SegmentsCross : std::invalid_argument {
  SegmentsCross(const std::string& message, std::size_t segment_id, std::size_t other_id)
      : std::invalid_argument(message), segment(segment_id), other(other_id) {}
  std::size_t segment, other;
};

struct TriangulationReport {
  std::size_t duplicates = 0;          // points equal to an earlier one, merged into it
  std::size_t segment_splits = 0;      // segments cut at a point lying on them
  std::size_t duplicate_segments = 0;  // segments given twice (or of zero length), kept once
  std::size_t crossings = 0;           // points inserted where segments cross
  bool collinear = false;              // every point on one line: no triangle
};

class Triangulation {
 public:
  static constexpr std::int32_t kInfinite = -1;
  static constexpr std::int32_t kNone = -1;

  // Inserts every point, in a spatially sorted randomised order. Points must be finite.
  explicit Triangulation(std::span<const Vec2> points);

  // Makes segment a-b (point ids) an edge, cut where points lie on it. Where it crosses a segment
  // inserted before: with split_crossings, both are cut at their crossing point (rounded: a new
  // point); else, or when the rounded point would fold a triangle, it throws SegmentsCross naming both.
  void insert_segment(std::int32_t a, std::int32_t b, std::size_t id);
  void split_crossings(bool on) { split_crossings_ = on; }

  [[nodiscard]] const TriangulationReport& report() const { return report_; }

  // Triangle slots, ghosts included; a ghost has kInfinite among its vertices.
  [[nodiscard]] std::size_t slot_count() const { return slots_.size() / 6; }
  // The point (input id) half-edge e leaves from, or kInfinite.
  [[nodiscard]] std::int32_t vertex(std::int32_t half_edge) const {
    const std::int32_t v = vertex_at(half_edge);
    return v == kInfinite ? kInfinite : order_[v];
  }
  [[nodiscard]] std::int32_t twin(std::int32_t half_edge) const { return twin_at(half_edge); }
  [[nodiscard]] bool constrained(std::int32_t half_edge) const { return segment(half_edge) != kNone; }
  // The segment (insert_segment's id) a constrained edge came from; kNone for the others.
  [[nodiscard]] std::int32_t segment(std::int32_t half_edge) const {
    return segments_.empty() ? kNone : segments_[half_edge];
  }
  [[nodiscard]] bool ghost(std::int32_t triangle) const {
    return vertex_at(3 * triangle) == kInfinite || vertex_at(3 * triangle + 1) == kInfinite ||
           vertex_at(3 * triangle + 2) == kInfinite;
  }
  // The real triangle holding p (any one when p is on an edge or a vertex), or kNone outside the hull.
  [[nodiscard]] std::int32_t find(const Vec2& p) const;

  // Points, by id: the input's, then those inserted since (ids from the input's count on).
  [[nodiscard]] std::size_t point_count() const { return points_.size(); }
  [[nodiscard]] const Vec2& point(std::int32_t id) const { return points_[rank_[id]]; }
  // Inserts a point into the triangulation (a Steiner point); returns its id, the id of the point it
  // coincides with, or kNone (nothing inserted) when it lies on a segment or a corner of the triangle
  // holding it is nearer than `clearance`.
  std::int32_t insert_point(const Vec2& p, double clearance = 0);
  // Moves a point that is on no segment and not on the hull to p, if every triangle around it stays
  // counter-clockwise, and makes the triangulation Delaunay again around it. False: nothing moved.
  bool move_point(std::int32_t id, const Vec2& p);
  // Flips the edge of half-edge e when it is no segment, not on the hull, and its two triangles form a
  // strictly convex quadrilateral (the new edge joins the vertices opposite it); false otherwise.
  bool flip_if_convex(std::int32_t e);
  // A half-edge leaving the point (the others: twin(prev(e)) in turn), kNone if it is no vertex.
  [[nodiscard]] std::int32_t edge_from(std::int32_t id) const { return vertex_edge_[merged_[rank_[id]]]; }

  static std::int32_t next(std::int32_t e) { return e % 3 == 2 ? e - 2 : e + 1; }
  static std::int32_t prev(std::int32_t e) { return e % 3 == 0 ? e + 2 : e - 1; }

 private:
  enum class Where : std::uint8_t { inside, on_edge, on_vertex, outside };
  struct Location {
    Where where;
    std::int32_t half_edge;  // the triangle (its first half-edge), the edge, or an edge leaving the vertex
  };

  [[nodiscard]] Location locate(const Vec2& p, std::int32_t start) const;
  [[nodiscard]] bool in_circle(std::int32_t triangle, const Vec2& p) const;
  void insert(std::int32_t point, Location at);
  // Vertex `point` coincides with `vertex`: merged into it.
  void merge(std::int32_t point, std::int32_t vertex);
  void set_triangle(std::int32_t t, std::int32_t a, std::int32_t b, std::int32_t c);
  std::int32_t add_triangle(std::int32_t a, std::int32_t b, std::int32_t c);
  void link(std::int32_t e, std::int32_t f) {
    twin_at(e) = f;
    twin_at(f) = e;
  }
  void split_triangle(std::int32_t triangle, std::int32_t point);
  void split_edge(std::int32_t half_edge, std::int32_t point);
  // Flips the edge of half-edge e (a to b in triangle a b c, its twin in b a d): the slots then hold
  // c a d and d b c.
  void flip(std::int32_t e);
  void legalize(std::int32_t point);
  [[nodiscard]] std::int32_t find_half_edge(std::int32_t from, std::int32_t to) const;
  using Edge = std::array<std::int32_t, 2>;
  // The edges crossed by the segment from vertex a, and the vertex it reaches (b, or one on the way).
  // With `crossing` set to the constrained edge it meets, and kNone returned, when it crosses a segment.
  std::int32_t crossed_edges(std::int32_t a, std::int32_t b, std::size_t id, std::vector<Edge>& crossed,
                             std::int32_t& crossing);
  // Cuts the constrained edge x where segment a-b crosses it; returns the new point's vertex.
  std::int32_t split_at_crossing(std::int32_t a, std::int32_t b, std::int32_t x, std::size_t id);
  void flip_out(std::int32_t a, std::int32_t to, std::vector<Edge>& crossed, std::vector<Edge>& created);
  void restore_delaunay(std::vector<Edge>& edges);
  // Marks the edge as the segment's; false (and counted) when another segment holds it already.
  bool constrain(std::int32_t half_edge, std::int32_t segment);

  // Vertex k is input point order_[k]; point p is vertex rank_[p]. Everything below uses vertex ids.
  HugeVector<std::int32_t> order_;
  HugeVector<std::int32_t> rank_;
  HugeVector<Vec2> points_;
  HugeVector<std::int32_t> merged_;
  // Per triangle slot: its three vertices, then its three half-edges' twins (one cache line holds
  // most of what a walk or a flip reads of a triangle).
  HugeVector<std::int32_t> slots_;
  std::int32_t& vertex_at(std::int32_t e) { return slots_[e + e / 3 * 3]; }
  std::int32_t& twin_at(std::int32_t e) { return slots_[e + e / 3 * 3 + 3]; }
  [[nodiscard]] std::int32_t vertex_at(std::int32_t e) const { return slots_[e + e / 3 * 3]; }
  [[nodiscard]] std::int32_t twin_at(std::int32_t e) const { return slots_[e + e / 3 * 3 + 3]; }
  HugeVector<std::int32_t> segments_;     // per half-edge once a segment is in: its segment, or kNone
  HugeVector<std::int32_t> vertex_edge_;  // per vertex: a half-edge leaving it
  std::vector<std::int32_t> stack_;       // edges to legalise
  std::int32_t last_ = 0;                 // a triangle of the last inserted point: where walks start
  TriangulationReport report_;
  bool split_crossings_ = false;
};

}  // namespace basinmesh::delaunay
