#include "triangle_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basinmesh::assembly {
namespace {

double orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// Segment pq through the inside of triangle abc (touching an edge or lying in its plane is not).
bool crosses(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double sp = orient(a, b, c, p), sq = orient(a, b, c, q);
  if (!(sp * sq < 0)) return false;
  const double s1 = orient(p, q, a, b), s2 = orient(p, q, b, c), s3 = orient(p, q, c, a);
  return (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
}

}  // namespace

TriangleObstacles::TriangleObstacles(const VolumeMesh& mesh, std::vector<std::array<std::int64_t, 3>> triangles)
    : mesh_(&mesh), triangles_(std::move(triangles)) {
  if (triangles_.empty()) return;
  double x1 = -std::numeric_limits<double>::max(), y1 = x1, edges = 0;
  x0_ = y0_ = std::numeric_limits<double>::max();
  for (const auto& t : triangles_)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = point(t[k]), b = point(t[(k + 1) % 3]);
      x0_ = std::min(x0_, a[0]);
      y0_ = std::min(y0_, a[1]);
      x1 = std::max(x1, a[0]);
      y1 = std::max(y1, a[1]);
      edges += std::hypot(b[0] - a[0], b[1] - a[1]);
    }
  // Cells about as wide as the triangles (at most 1024 a side).
  cell_ = std::max({edges / (3.0 * static_cast<double>(triangles_.size())), (x1 - x0_) / 1024, (y1 - y0_) / 1024,
                    1e-9 * (std::abs(x1) + std::abs(y1) + 1)});
  nx_ = static_cast<std::size_t>((x1 - x0_) / cell_) + 1;
  ny_ = static_cast<std::size_t>((y1 - y0_) / cell_) + 1;
  buckets_.resize(nx_ * ny_);
  auto given = std::move(triangles_);
  triangles_.clear();
  for (const auto& t : given) add(t);
}

void TriangleObstacles::add(const std::array<std::int64_t, 3>& triangle) {
  if (buckets_.empty()) return;  // nothing to avoid: none added
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto v : triangle) {
    const Vec3 p = point(v);
    x0 = std::min(x0, p[0]);
    y0 = std::min(y0, p[1]);
    x1 = std::max(x1, p[0]);
    y1 = std::max(y1, p[1]);
  }
  for (std::size_t j = row(y0); j <= row(y1); ++j)
    for (std::size_t i = column(x0); i <= column(x1); ++i) buckets_[j * nx_ + i].push_back(triangles_.size());
  triangles_.push_back(triangle);
}

std::size_t TriangleObstacles::column(double x) const {
  return std::min(nx_ - 1, static_cast<std::size_t>(std::max(0.0, (x - x0_) / cell_)));
}
std::size_t TriangleObstacles::row(double y) const {
  return std::min(ny_ - 1, static_cast<std::size_t>(std::max(0.0, (y - y0_) / cell_)));
}

Vec3 TriangleObstacles::point(std::int64_t id) const {
  const auto o = static_cast<std::size_t>(id) * 3;
  return {mesh_->points[o], mesh_->points[o + 1], mesh_->points[o + 2]};
}

std::vector<std::size_t> TriangleObstacles::near(double x0, double y0, double x1, double y1) const {
  std::vector<std::size_t> out;
  if (buckets_.empty()) return out;
  for (std::size_t j = row(y0); j <= row(y1); ++j)
    for (std::size_t i = column(x0); i <= column(x1); ++i)
      out.insert(out.end(), buckets_[j * nx_ + i].begin(), buckets_[j * nx_ + i].end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool TriangleObstacles::crossed_by(const std::array<std::int64_t, 4>& base, const Vec3& apex) const {
  if (buckets_.empty()) return false;
  std::array<Vec3, 4> b{};
  double x0 = apex[0], y0 = apex[1], x1 = apex[0], y1 = apex[1];
  for (int k = 0; k < 4; ++k) {
    b[k] = point(base[k]);
    x0 = std::min(x0, b[k][0]);
    y0 = std::min(y0, b[k][1]);
    x1 = std::max(x1, b[k][0]);
    y1 = std::max(y1, b[k][1]);
  }
  for (const std::size_t t : near(x0, y0, x1, y1)) {
    const auto& tri = triangles_[t];
    const std::array<Vec3, 3> c{point(tri[0]), point(tri[1]), point(tri[2])};
    auto shares = [&](std::int64_t v) { return std::find(tri.begin(), tri.end(), v) != tri.end(); };
    for (int k = 0; k < 4; ++k) {
      // The side edge from base corner k to the apex through the triangle.
      if (!shares(base[k]) && crosses(b[k], apex, c[0], c[1], c[2])) return true;
      // The triangle's edges through the side (k, k+1, apex).
      const int l = (k + 1) % 4;
      for (int e = 0; e < 3; ++e) {
        const std::int64_t u = tri[e], v = tri[(e + 1) % 3];
        if (u == base[k] || u == base[l] || v == base[k] || v == base[l]) continue;
        if (crosses(c[e], c[(e + 1) % 3], b[k], b[l], apex)) return true;
      }
    }
  }
  return false;
}

}  // namespace basinmesh::assembly
