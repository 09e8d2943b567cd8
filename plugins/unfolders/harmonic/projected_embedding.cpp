#include "projected_embedding.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <stdexcept>

namespace basinmesh::unfolding {

// Minimises sum over triangles T, over T's edges (a, b), of |(u_a - u_b) - (xy_a - xy_b)|^2 / l^2
// with xy of T's own 3D corners and l the edge's 3D length: the normal equations are a weighted
// graph Laplacian (each edge counted once per triangle) with the 3D edges' plan vectors on the right.
std::vector<Vec2> projected_embedding(const UnfoldedHorizon& horizon, std::size_t n,
                                      const std::vector<std::optional<Vec2>>& fixed) {
  std::vector<std::int64_t> unknown(n, -1);
  std::int64_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!fixed[i]) unknown[i] = count++;
  std::vector<Vec2> uv(n);
  for (std::size_t i = 0; i < n; ++i)
    if (fixed[i]) uv[i] = *fixed[i];
  if (count == 0) return uv;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(horizon.triangles.size() * 12);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 2);
  for (std::size_t t = 0; t < horizon.triangles.size(); ++t) {
    const auto& v = horizon.triangles[t];
    const auto& x = horizon.triangle_xyz[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % 3];
      const Vec3& pa = horizon.xyz[x[k]];
      const Vec3& pb = horizon.xyz[x[(k + 1) % 3]];
      // Relative: each edge weighs 1 / its 3D length squared, so that closing a gap stretches long
      // edges rather than folding the short ones beside a lip.
      const double l2 =
          (pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) + (pa[2] - pb[2]) * (pa[2] - pb[2]);
      if (!(l2 > 0)) continue;
      const double w = 1 / l2;
      // Both ends' equations: d/du_a of w |u_a - u_b - (pa - pb)|^2, and the same for b.
      for (const auto& [i, j, sign] : {std::tuple{a, b, 1.0}, std::tuple{b, a, -1.0}}) {
        if (unknown[i] < 0) continue;
        entries.emplace_back(unknown[i], unknown[i], w);
        if (unknown[j] >= 0)
          entries.emplace_back(unknown[i], unknown[j], -w);
        else
          for (int d = 0; d < 2; ++d) rhs(unknown[i], d) += w * uv[j][d];
        for (int d = 0; d < 2; ++d) rhs(unknown[i], d) += w * sign * (pa[d] - pb[d]);
      }
    }
  }
  Eigen::SparseMatrix<double> m(count, count);
  m.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("the projection's system is singular (a part of the horizon fixed nowhere?)");
  const Eigen::MatrixXd x = solver.solve(rhs);
  for (std::size_t i = 0; i < n; ++i)
    if (unknown[i] >= 0) uv[i] = {x(unknown[i], 0), x(unknown[i], 1)};
  return uv;
}

}  // namespace basinmesh::unfolding
