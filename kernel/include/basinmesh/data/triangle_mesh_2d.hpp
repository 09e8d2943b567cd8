#pragma once
// A planar triangle mesh, or the input of a triangulation: points, counter-clockwise triangles,
// constrained segments with boundary labels, and hole seeds (a planar straight-line graph when it
// has no triangles yet).
#include <basinmesh/data/data.hpp>
#include <basinmesh/data/geometry.hpp>

#include <cstdint>
#include <vector>

namespace basinmesh {

class TriangleMesh2D : public DataOf<TriangleMesh2D> {
 public:
  static constexpr std::string_view kTypeName = "basinmesh.TriangleMesh2D@1";

  CoordinateSystem crs;
  std::vector<double> points;                // x y per point
  std::vector<std::int32_t> triangles;       // 3 point ids per triangle, counter-clockwise
  std::vector<std::int32_t> segments;        // 2 point ids per constrained edge (borders, faults, hole rims)
  std::vector<std::int32_t> segment_labels;  // per segment: its boundary label (0 when unlabelled)
  std::vector<double> holes;                 // x y per hole seed: the region around it is no part of the mesh
  std::vector<NamedArray> point_data;
  std::vector<NamedArray> cell_data;  // per triangle

  [[nodiscard]] std::size_t point_count() const { return points.size() / 2; }
  [[nodiscard]] std::size_t triangle_count() const { return triangles.size() / 3; }
  [[nodiscard]] std::size_t segment_count() const { return segments.size() / 2; }
  [[nodiscard]] Vec2 point(std::size_t id) const { return {points[2 * id], points[2 * id + 1]}; }
};

}  // namespace basinmesh
