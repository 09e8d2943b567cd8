#include "surface_distance.hpp"

#include <basinmesh/data/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace basinmesh::quality {
namespace {

using vec3::dot, vec3::minus;

// The point of triangle abc nearest p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = minus(b, a), ac = minus(c, a), ap = minus(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = minus(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const auto along = [](const Vec3& o, const Vec3& d, double t) {
    return Vec3{o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
  };
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return along(a, ab, d1 / (d1 - d3));
  const Vec3 cp = minus(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return along(a, ac, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return along(b, minus(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0)) return a;  // degenerate triangle: its vertices were tried above
  const double v = vb / denom, w = vc / denom;
  return {a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w};
}

}  // namespace

SurfaceDistance::SurfaceDistance(std::vector<Vec3> points, std::vector<std::array<std::uint32_t, 3>> triangles)
    : points_(std::move(points)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) return;
  double x1 = -std::numeric_limits<double>::max(), y1 = x1;
  x0_ = y0_ = std::numeric_limits<double>::max();
  for (const auto& p : points_) {
    x0_ = std::min(x0_, p[0]);
    y0_ = std::min(y0_, p[1]);
    x1 = std::max(x1, p[0]);
    y1 = std::max(y1, p[1]);
  }
  // About one triangle per bucket.
  const double area = std::max((x1 - x0_) * (y1 - y0_), 1e-300);
  size_ = std::max(std::sqrt(area / static_cast<double>(triangles_.size())), 1e-12);
  nx_ = std::clamp(static_cast<int>((x1 - x0_) / size_) + 1, 1, 4096);
  ny_ = std::clamp(static_cast<int>((y1 - y0_) / size_) + 1, 1, 4096);
  size_ = std::max((x1 - x0_) / nx_, (y1 - y0_) / ny_) * (1 + 1e-12) + 1e-12;
  buckets_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}, hi[2] = {-lo[0], -lo[1]};
    for (const auto v : triangles_[t])
      for (int d = 0; d < 2; ++d) {
        lo[d] = std::min(lo[d], points_[v][d]);
        hi[d] = std::max(hi[d], points_[v][d]);
      }
    const int i0 = std::clamp(static_cast<int>((lo[0] - x0_) / size_), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>((hi[0] - x0_) / size_), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>((lo[1] - y0_) / size_), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>((hi[1] - y0_) / size_), 0, ny_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        buckets_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)].push_back(
            static_cast<std::uint32_t>(t));
  }
}

double SurfaceDistance::to_triangle(const Vec3& p, std::size_t t) const {
  const auto& tri = triangles_[t];
  const Vec3 q = closest_on_triangle(p, points_[tri[0]], points_[tri[1]], points_[tri[2]]);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

double SurfaceDistance::operator()(const Vec3& p) const {
  if (triangles_.empty()) return std::numeric_limits<double>::infinity();
  const int ci = std::clamp(static_cast<int>((p[0] - x0_) / size_), 0, nx_ - 1);
  const int cj = std::clamp(static_cast<int>((p[1] - y0_) / size_), 0, ny_ - 1);
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r <= std::max(nx_, ny_); ++r) {
    // Every bucket of ring r lies at least (r - 1) bucket sizes away in plan.
    if (r > 1 && (r - 1) * size_ > best) break;
    for (int j = cj - r; j <= cj + r; ++j)
      for (int i = ci - r; i <= ci + r; ++i) {
        if (std::max(std::abs(i - ci), std::abs(j - cj)) != r || i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
        for (const auto t :
             buckets_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)])
          best = std::min(best, to_triangle(p, t));
      }
  }
  return best;
}

}  // namespace basinmesh::quality
