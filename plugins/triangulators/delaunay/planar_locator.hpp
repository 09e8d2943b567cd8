#pragma once
// Point location in any planar triangle mesh (not only a Delaunay one): the triangles filed by the
// cells of a uniform grid over the mesh's bounding box that their own boxes touch, about one triangle
// per cell; a query tests the triangles of its cell.
#include <basinmesh/data/geometry.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace basinmesh::delaunay {

// The barycentric weights of p in triangle a b c (extrapolating outside it).
inline std::array<double, 3> barycentric(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  const double la = ((b[0] - p[0]) * (c[1] - p[1]) - (b[1] - p[1]) * (c[0] - p[0])) / area;
  const double lb = ((c[0] - p[0]) * (a[1] - p[1]) - (c[1] - p[1]) * (a[0] - p[0])) / area;
  return {la, lb, 1 - la - lb};
}

class PlanarLocator {
 public:
  // `points`: x y per point; `triangles`: 3 point ids each. Both must outlive the locator.
  PlanarLocator(std::span<const double> points, std::span<const std::int32_t> triangles);

  struct Hit {
    std::int32_t triangle = -1;              // -1: in no triangle
    std::array<double, 3> weights{0, 0, 0};  // barycentric, of the triangle's corners
  };
  // With `nearest`, a point in no triangle (just outside the border) gets the triangle it is least
  // outside of among those of its cell, or of the nearest ring of cells (up to 3) that has any, the
  // weights extrapolating; -1 when none has.
  [[nodiscard]] Hit locate(const Vec2& p, bool nearest = false) const;
  // The P1 field of `values` (one per point) at p, NaN where locate finds no triangle.
  [[nodiscard]] double interpolate(const Vec2& p, std::span<const double> values, bool nearest = false) const;

 private:
  [[nodiscard]] std::size_t cell(double v, int axis) const;
  std::span<const double> points_;
  std::span<const std::int32_t> triangles_;
  std::array<double, 2> lo_{0, 0}, size_{1, 1};
  std::array<std::size_t, 2> cells_{1, 1};
  std::vector<std::size_t> start_;
  std::vector<std::int32_t> items_;
};

}  // namespace basinmesh::delaunay
