#include "horizon_plan.hpp"

#include <algorithm>

namespace basinmesh::smoothing {

HorizonPlan::HorizonPlan(const UnfoldedHorizon& unfolded) : unfolded_(unfolded) {
  plan_.uv.reserve(unfolded.xyz.size());
  for (const auto& p : unfolded.xyz) plan_.uv.push_back({p[0], p[1]});
  plan_.triangles = unfolded.triangle_xyz;
  locator_ = std::make_unique<mapping::TriangleLocator>(plan_);
}

std::optional<Landing> HorizonPlan::land(std::int32_t block, const Vec2& target) const {
  const auto where =
      locator_->locate(target, 1e-9, [&](std::size_t t) { return unfolded_.triangle_block[t] == block; });
  if (!where) return std::nullopt;
  auto l = where->barycentric;
  double sum = 0;
  for (double& value : l) sum += value = std::max(value, 0.0);
  Landing out{{0, 0, 0}, {0, 0}, {0, 0}};
  std::array<Vec3, 3> p{};
  for (int k = 0; k < 3; ++k) {
    const double f = l[k] / sum;
    p[k] = unfolded_.xyz[unfolded_.triangle_xyz[where->triangle][k]];
    const Vec2& q = unfolded_.uv[unfolded_.triangles[where->triangle][k]];
    for (int d = 0; d < 3; ++d) out.xyz[d] += f * p[k][d];
    out.uv[0] += f * q[0];
    out.uv[1] += f * q[1];
  }
  // The triangle's plane z = z0 + sx (x - x0) + sy (y - y0), by Cramer's rule.
  const double ax = p[1][0] - p[0][0], ay = p[1][1] - p[0][1], az = p[1][2] - p[0][2];
  const double bx = p[2][0] - p[0][0], by = p[2][1] - p[0][1], bz = p[2][2] - p[0][2];
  const double det = ax * by - ay * bx;
  if (std::abs(det) > 1e-12 * (ax * ax + ay * ay + bx * bx + by * by))
    out.slope = {(az * by - ay * bz) / det, (ax * bz - az * bx) / det};
  return out;
}

namespace {

double turn(const Vec3& o, const Vec3& a, const Vec3& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

}  // namespace

bool next_to_fault_path(const GridStack& grids, const HorizonGrid& g, std::uint32_t i, std::uint32_t j) {
  for (std::uint32_t jj = j ? j - 1 : 0; jj <= std::min(j + 1, grids.nj - 1); ++jj)
    for (std::uint32_t ii = i ? i - 1 : 0; ii <= std::min(i + 1, grids.ni - 1); ++ii)
      if (g.flags[grids.node(ii, jj)] & kFaultPath) return true;
  return false;
}

bool unfolded_in_plan(const GridStack& grids, const HorizonGrid& g) {
  for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
    for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
      const auto& walls = g.edge_fault[grids.node(i, j)];
      if (walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0) continue;
      const std::array<Vec3, 4> p = quad_corners(grids, g, i, j);
      for (int k = 0; k < 4; ++k)
        if (!(turn(p[k], p[(k + 1) % 4], p[(k + 3) % 4]) > 0)) return false;
    }
  return true;
}

}  // namespace basinmesh::smoothing
