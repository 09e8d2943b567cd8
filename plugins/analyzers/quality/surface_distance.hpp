#pragma once
// The exact distance from a point to a triangulated surface (a horizon), found
// through buckets over the triangles' plan extents: a triangle's 3D distance
// is at least its plan distance, so rings of buckets are searched outwards
// only until they lie farther in plan than the best distance found.
#include <basinmesh/data/geometry.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace basinmesh::quality {

class SurfaceDistance {
 public:
  SurfaceDistance(std::vector<Vec3> points, std::vector<std::array<std::uint32_t, 3>> triangles);
  [[nodiscard]] double operator()(const Vec3& p) const;

 private:
  [[nodiscard]] double to_triangle(const Vec3& p, std::size_t t) const;

  std::vector<Vec3> points_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  double x0_ = 0, y0_ = 0, size_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::uint32_t>> buckets_;
};

}  // namespace basinmesh::quality
