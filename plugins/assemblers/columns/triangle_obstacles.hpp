#pragma once
// Triangles that a pyramid the fault bands put on a column cell's face must not cross: the
// fault inside the band, and the sides of the pyramids placed before it. Where the fault runs
// close over such a face (a gently dipping fault), or two faces of one band cell carry pyramids
// (its floor and its side on a coarse grid), an apex would poke through and TetGen would be
// given a surface that intersects itself. Bucketed in plan: a query looks at the triangles nearby.
#include <basinmesh/data/volume_mesh.hpp>

#include <array>
#include <vector>

namespace basinmesh::assembly {

class TriangleObstacles {
 public:
  TriangleObstacles() = default;
  // The buckets are sized by these triangles (more can be added anywhere later).
  TriangleObstacles(const VolumeMesh& mesh, const std::vector<std::array<std::int64_t, 3>>& triangles);
  void add(const std::array<std::int64_t, 3>& triangle);

  // Whether the pyramid over base (point ids) with the new apex crosses a triangle: one of its
  // side edges through a triangle, or a triangle's edge through one of its sides, where the two
  // share no point.
  [[nodiscard]] bool crossed_by(const std::array<std::int64_t, 4>& base, const Vec3& apex) const;

 private:
  struct PlanBox {
    double x0, y0, x1, y1;
  };
  [[nodiscard]] Vec3 point(std::int64_t id) const;
  template <std::size_t N>
  [[nodiscard]] PlanBox box(const std::array<std::int64_t, N>& ids) const;
  [[nodiscard]] std::vector<std::size_t> near(const PlanBox& b) const;
  [[nodiscard]] std::size_t column(double x) const;
  [[nodiscard]] std::size_t row(double y) const;

  const VolumeMesh* mesh_ = nullptr;
  std::vector<std::array<std::int64_t, 3>> triangles_;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> buckets_;  // triangles whose plan box meets each cell
};

}  // namespace basinmesh::assembly
