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
