#include "cell_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basinmesh::assembly {
namespace {

double det(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// The soft minimum -log(sum exp(-beta d_i)) / beta of the distances, with its gradient and
// (the negative of) its Hessian.
struct SoftMin {
  double value = 0;
  Vec3 gradient{0, 0, 0};
  std::array<Vec3, 3> curvature{};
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
    const Vec3& n = sides[i].normal;
    for (int a = 0; a < 3; ++a) {
      out.gradient[a] += p * n[a];
      for (int b = 0; b < 3; ++b) out.curvature[a][b] += beta * p * n[a] * n[b];
    }
  }
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) out.curvature[a][b] -= beta * out.gradient[a] * out.gradient[b];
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
      // Newton's step s: (curvature + a little) s = gradient; the little keeps it solvable
      // along directions no nearby plane bounds.
      auto m = f.curvature;
      for (int a = 0; a < 3; ++a) m[a][a] += 1e-6 * beta;
      const Vec3 c0{m[0][0], m[1][0], m[2][0]}, c1{m[0][1], m[1][1], m[2][1]}, c2{m[0][2], m[1][2], m[2][2]};
      const double dm = det(c0, c1, c2);
      if (!(std::abs(dm) > 0)) break;
      Vec3 s{det(f.gradient, c1, c2) / dm, det(c0, f.gradient, c2) / dm, det(c0, c1, f.gradient) / dm};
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
