#include "mean_value_embedding.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <cmath>
#include <stdexcept>

namespace basinmesh::unfolding {
namespace {

double length(const Vec3& a, const Vec3& b) { return std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]); }

// tan of half the angle between u and v, without acos: |u×v| / (|u||v| + u·v).
double tan_half_angle(const Vec3& o, const Vec3& a, const Vec3& b) {
  const Vec3 u{a[0] - o[0], a[1] - o[1], a[2] - o[2]};
  const Vec3 v{b[0] - o[0], b[1] - o[1], b[2] - o[2]};
  const Vec3 c{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double denominator =
      std::hypot(u[0], u[1], u[2]) * std::hypot(v[0], v[1], v[2]) + (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]);
  return denominator > 0 ? std::hypot(c[0], c[1], c[2]) / denominator : 0.0;
}

}  // namespace

std::vector<Vec2> mean_value_embedding(const UnfoldedHorizon& horizon, std::size_t n,
                                       const std::vector<std::optional<Vec2>>& fixed) {
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> entries;
  entries.reserve(horizon.triangles.size() * 9 + n);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), 2);
  auto couple = [&](std::uint32_t i, std::uint32_t j, double w) {
    if (fixed[i]) return;
    entries.emplace_back(i, i, w);
    if (fixed[j]) {
      rhs(i, 0) += w * (*fixed[j])[0];
      rhs(i, 1) += w * (*fixed[j])[1];
    } else {
      entries.emplace_back(i, j, -w);
    }
  };
  for (std::size_t t = 0; t < horizon.triangles.size(); ++t) {
    const auto& v = horizon.triangles[t];
    const auto& x = horizon.triangle_xyz[t];
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3;
      const int k2 = (k + 2) % 3;
      const Vec3& o = horizon.xyz[x[k]];
      const Vec3& a = horizon.xyz[x[k1]];
      const Vec3& b = horizon.xyz[x[k2]];
      const double h = tan_half_angle(o, a, b);
      if (const double la = length(o, a); la > 0) couple(v[k], v[k1], h / la);
      if (const double lb = length(o, b); lb > 0) couple(v[k], v[k2], h / lb);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (fixed[i]) {
      entries.emplace_back(i, i, 1.0);
      rhs(static_cast<Eigen::Index>(i), 0) = (*fixed[i])[0];
      rhs(static_cast<Eigen::Index>(i), 1) = (*fixed[i])[1];
    }
  Eigen::SparseMatrix<double> a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> solver;
  solver.compute(a);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("the mean-value system is singular: " + solver.lastErrorMessage());
  const Eigen::MatrixXd x = solver.solve(rhs);
  std::vector<Vec2> uv(n);
  for (std::size_t i = 0; i < n; ++i) uv[i] = {x(static_cast<Eigen::Index>(i), 0), x(static_cast<Eigen::Index>(i), 1)};
  return uv;
}

std::vector<std::size_t> folded_triangles(const UnfoldedHorizon& horizon) {
  std::vector<std::size_t> out;
  for (std::size_t t = 0; t < horizon.triangles.size(); ++t) {
    const Vec2& a = horizon.uv[horizon.triangles[t][0]];
    const Vec2& b = horizon.uv[horizon.triangles[t][1]];
    const Vec2& c = horizon.uv[horizon.triangles[t][2]];
    const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (!(area > 0)) out.push_back(t);
  }
  return out;
}

}  // namespace basinmesh::unfolding
