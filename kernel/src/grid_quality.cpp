#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/data/grid_quality.hpp>

#include <cmath>
#include <numbers>

namespace basinmesh {
namespace {

constexpr double kDegree = 180.0 / std::numbers::pi;

double angle_deviation(const Vec2& o, const Vec2& a, const Vec2& b) {
  const double ux = a[0] - o[0], uy = a[1] - o[1], vx = b[0] - o[0], vy = b[1] - o[1];
  const double theta = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
  return std::abs(theta * kDegree - 90.0);
}

}  // namespace

std::array<Vec3, 2> column_edge(const GridStack& grids, const HorizonGrid& top, const HorizonGrid& bottom,
                                std::uint32_t i, std::uint32_t j) {
  const int sector = i + 1 < grids.ni ? (j + 1 < grids.nj ? 0 : 6) : (j + 1 < grids.nj ? 2 : 4);
  const std::size_t n = grids.node(i, j);
  return {copy_xyz(top, n, node_copy(grids, top, i, j, sector)),
          copy_xyz(bottom, n, node_copy(grids, bottom, i, j, sector))};
}

double tilt_degrees(const Vec3& a, const Vec3& b) {
  return std::atan2(std::hypot(a[0] - b[0], a[1] - b[1]), std::abs(a[2] - b[2])) * kDegree;
}

GridQuality grid_quality(const GridStack& grids) {
  GridQuality q;
  for (const auto& g : grids.horizons) {
    if (g.xyz.size() != grids.nodes_per_horizon()) continue;
    for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
        const auto& walls = g.edge_fault[grids.node(i, j)];
        if (walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0) continue;  // two triangles, not a quad
        const std::array<Vec3, 4> p = quad_corners(grids, g, i, j);
        double worst = 0;
        for (int k = 0; k < 4; ++k)
          worst = std::max(worst, angle_deviation({p[k][0], p[k][1]}, {p[(k + 1) % 4][0], p[(k + 1) % 4][1]},
                                                  {p[(k + 3) % 4][0], p[(k + 3) % 4][1]}));
        q.orthogonality.push_back(quad_orthogonality(p));
        q.xy_angle_deviation.push_back(worst);
      }
  }
  for (std::size_t h = 0; h + 1 < grids.horizons.size(); ++h) {
    const HorizonGrid& top = grids.horizons[h];
    const HorizonGrid& bottom = grids.horizons[h + 1];
    if (top.xyz.empty() || bottom.xyz.empty()) continue;
    for (std::uint32_t j = 0; j < grids.nj; ++j)
      for (std::uint32_t i = 0; i < grids.ni; ++i) {
        const auto [a, b] = column_edge(grids, top, bottom, i, j);
        q.column_tilt.push_back(tilt_degrees(a, b));
      }
  }
  return q;
}

}  // namespace basinmesh
