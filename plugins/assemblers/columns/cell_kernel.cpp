#include "cell_kernel.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace basinmesh::assembly {
namespace {

// The soft minimum -log(sum exp(-beta d_i)) / beta of the distances, with its gradient and
// (the negative of) its Hessian.
struct SoftMin {
  double value = 0;
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  Eigen::Matrix3d curvature = Eigen::Matrix3d::Zero();
};

SoftMin soft_min(const std::vector<HalfSpace>& sides, const Vec3& x, double beta) {
  std::vector<double> d(sides.size());
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const Vec3& n = sides[i].normal;
    d[i] = n[0] * x[0] + n[1] * x[1] + n[2] * x[2] - sides[i].offset;
  }
  const double nearest = *std::min_element(d.begin(), d.end());
  double total = 0;
  for (auto& v : d) total += (v = std::exp(-beta * (v - nearest)));  // v becomes a weight
  SoftMin out;
  out.value = nearest - std::log(total) / beta;
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const double p = d[i] / total;
    const Eigen::Vector3d n(sides[i].normal[0], sides[i].normal[1], sides[i].normal[2]);
    out.gradient += p * n;
    out.curvature += beta * p * n * n.transpose();
  }
  out.curvature -= beta * out.gradient * out.gradient.transpose();
  return out;
}

}  // namespace

HalfSpace inner_side(const Vec3& corner, const Vec3& b, const Vec3& c) {
  const Vec3 e{b[0] - corner[0], b[1] - corner[1], b[2] - corner[2]};
  const Vec3 f{c[0] - corner[0], c[1] - corner[1], c[2] - corner[2]};
  Vec3 n{e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]};
  const double length = std::hypot(n[0], n[1], n[2]);
  if (length > 0)
    for (auto& v : n) v /= length;
  return {n, n[0] * corner[0] + n[1] * corner[1] + n[2] * corner[2]};
}

Vec3 deepest_point(const std::vector<HalfSpace>& sides, Vec3 x, double size) {
  if (sides.empty() || !(size > 0)) return x;
  for (const double sharpness : {4.0, 16.0, 64.0, 256.0, 1024.0, 4096.0}) {
    const double beta = sharpness / size;
    for (int iteration = 0; iteration < 50; ++iteration) {
      const SoftMin f = soft_min(sides, x, beta);
      // Newton's step s: (curvature + a little) s = gradient; the curvature is a covariance of
      // the normals (semi-definite), the little keeps it solvable along directions no nearby
      // plane bounds.
      const Eigen::Matrix3d m = f.curvature + 1e-6 * beta * Eigen::Matrix3d::Identity();
      const Eigen::Vector3d step = m.ldlt().solve(f.gradient);
      if (!step.allFinite()) break;
      Vec3 s{step[0], step[1], step[2]};
      // Backtracking: the soft minimum must rise.
      bool rose = false;
      for (int halving = 0; halving < 30 && !rose; ++halving) {
        const Vec3 y{x[0] + s[0], x[1] + s[1], x[2] + s[2]};
        if (soft_min(sides, y, beta).value > f.value) {
          x = y;
          rose = true;
        } else {
          for (auto& v : s) v /= 2;
        }
      }
      if (!rose || std::hypot(s[0], s[1], s[2]) < 1e-9 * size) break;
    }
  }
  return x;
}

}  // namespace basinmesh::assembly
