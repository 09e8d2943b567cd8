#include "hessian_recovery.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace basinmesh::adaptation {

std::vector<std::array<double, 3>> recover_hessians(const TriangleMesh2D& mesh, const std::vector<double>& values) {
  const auto n = mesh.point_count();
  std::vector<std::vector<std::int32_t>> ring(n);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j) ring[mesh.triangles[3 * t + i]].push_back(mesh.triangles[3 * t + j]);
  for (auto& r : ring) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  std::vector<std::array<double, 3>> hessians(n, {0, 0, 0});
  std::vector<std::int32_t> near;
  for (std::size_t v = 0; v < n; ++v) {
    near = ring[v];
    if (near.size() < 6) {
      for (const auto w : ring[v]) near.insert(near.end(), ring[w].begin(), ring[w].end());
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      near.erase(std::remove(near.begin(), near.end(), static_cast<std::int32_t>(v)), near.end());
    }
    if (near.size() < 5) continue;  // too few to fit: no curvature seen
    const auto p = mesh.point(v);
    double scale = 0;
    for (const auto w : near) scale = std::max(scale, std::hypot(mesh.point(w)[0] - p[0], mesh.point(w)[1] - p[1]));
    // f(w) - f(v) = g . d + 1/2 d^T H d, with d scaled to the neighbourhood (conditioning).
    Eigen::MatrixXd a(near.size(), 5);
    Eigen::VectorXd rhs(near.size());
    for (std::size_t k = 0; k < near.size(); ++k) {
      const double dx = (mesh.point(near[k])[0] - p[0]) / scale, dy = (mesh.point(near[k])[1] - p[1]) / scale;
      a.row(static_cast<Eigen::Index>(k)) << dx, dy, dx * dx / 2, dx * dy, dy * dy / 2;
      rhs(static_cast<Eigen::Index>(k)) = values[near[k]] - values[v];
    }
    const Eigen::VectorXd x = a.colPivHouseholderQr().solve(rhs);
    const double s2 = scale * scale;
    hessians[v] = {x(2) / s2, x(3) / s2, x(4) / s2};
  }
  return hessians;
}

}  // namespace basinmesh::adaptation
