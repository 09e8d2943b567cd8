#pragma once
// The grid edges near a fault path, by uniform bins over the path's bounding box: a segment of the path
// tests only the edges of the bins it overlaps instead of every edge of the grid.
#include <basinmesh/data/grid_stack.hpp>

#include <cstdint>
#include <vector>

namespace basinmesh::matching {

class EdgeBins {
 public:
  // The edges of a horizon's grid (positions uv) whose bounding box meets the points' box.
  EdgeBins(const GridStack& grids, const std::vector<Vec2>& uv, const std::vector<Vec2>& points);

  // The edges whose bounding box may meet box [x0, x1] x [y0, y1], each once, in the grid's order:
  // edge key 2 n + d from node n = j ni + i, d 0 east (to n + 1) and 1 north (to n + ni).
  [[nodiscard]] std::vector<std::uint64_t> near(double x0, double y0, double x1, double y1) const;

 private:
  double x0_ = 0, y0_ = 0, size_ = 1;
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<std::uint64_t> start_;  // bin b's edges: keys_[start_[b] .. start_[b + 1])
  std::vector<std::uint64_t> keys_;
  [[nodiscard]] std::int64_t column(double x) const;
  [[nodiscard]] std::int64_t row(double y) const;
};

}  // namespace basinmesh::matching
