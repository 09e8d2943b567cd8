#pragma once
// Point location in an unfolded horizon: a uniform bucket grid over the
// triangles' uv boxes, about two triangles per bucket.
#include <basinmesh/data/unfolded_model.hpp>

#include <functional>
#include <optional>

namespace basinmesh::mapping {

struct Location {
  std::size_t triangle = 0;
  std::array<double, 3> barycentric{};
};

class TriangleLocator {
 public:
  explicit TriangleLocator(const UnfoldedHorizon& horizon);
  // The triangle holding p (the one it is deepest inside), or the nearest within
  // `slack` (in barycentric units) when p sits on the border up to rounding.
  // `accept`, when given, restricts the search (to one fault block, say).
  [[nodiscard]] std::optional<Location> locate(const Vec2& p, double slack = 1e-9,
                                               const std::function<bool(std::size_t)>& accept = {}) const;
  [[nodiscard]] std::array<double, 3> barycentric(std::size_t triangle, const Vec2& p) const;
  // The 3D point of p in that triangle's own corners (barycentric weights clamped to the triangle).
  [[nodiscard]] Vec3 position(std::size_t triangle, const Vec2& p) const;

 private:
  // Per triangle: its first corner a and the inverse of [b - a, c - a], so that a point's barycentric
  // weights are two products away (a located point tries a dozen triangles).
  struct Frame {
    Vec2 a;
    std::array<double, 4> inverse;
  };
  const UnfoldedHorizon& h_;
  std::vector<Frame> frames_;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  std::size_t nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, items_;  // bucket b holds items_[start_[b] .. start_[b+1])
};

}  // namespace basinmesh::mapping
