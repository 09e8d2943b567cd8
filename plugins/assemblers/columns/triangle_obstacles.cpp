#include "triangle_obstacles.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace basinmesh::assembly {
namespace {

// Six times the signed volume of tetrahedron abcd: the side of plane abc that d lies on.
double orient(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const std::array<Vec3, 4> t{a, b, c, d};
  return cell_volume(CellType::tetra, t);
}

// Segment pq through the inside of triangle abc (touching an edge or lying in its plane is not).
bool crosses(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double sp = orient(a, b, c, p), sq = orient(a, b, c, q);
  if (!(sp * sq < 0)) return false;
  const double s1 = orient(p, q, a, b), s2 = orient(p, q, b, c), s3 = orient(p, q, c, a);
  return (s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0);
}

}  // namespace

TriangleObstacles::TriangleObstacles(const VolumeMesh& mesh, const std::vector<std::array<std::int64_t, 3>>& triangles)
    : mesh_(&mesh) {
  if (triangles.empty()) return;
  PlanBox all = box(triangles.front());
  double edges = 0;
  for (const auto& t : triangles) {
    const PlanBox b = box(t);
    all = {std::min(all.x0, b.x0), std::min(all.y0, b.y0), std::max(all.x1, b.x1), std::max(all.y1, b.y1)};
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = point(t[k]), q = point(t[(k + 1) % 3]);
      edges += std::hypot(q[0] - p[0], q[1] - p[1]);
    }
  }
  // Cells about as wide as the triangles (at most 1024 a side).
  x0_ = all.x0;
  y0_ = all.y0;
  cell_ = std::max({edges / (3.0 * static_cast<double>(triangles.size())), (all.x1 - all.x0) / 1024,
                    (all.y1 - all.y0) / 1024, 1e-9 * (std::abs(all.x1) + std::abs(all.y1) + 1)});
  nx_ = static_cast<std::size_t>((all.x1 - all.x0) / cell_) + 1;
  ny_ = static_cast<std::size_t>((all.y1 - all.y0) / cell_) + 1;
  buckets_.resize(nx_ * ny_);
  for (const auto& t : triangles) add(t);
}

void TriangleObstacles::add(const std::array<std::int64_t, 3>& triangle) {
  if (buckets_.empty()) return;  // nothing to avoid: none given
  const PlanBox b = box(triangle);
  for (std::size_t j = row(b.y0); j <= row(b.y1); ++j)
    for (std::size_t i = column(b.x0); i <= column(b.x1); ++i) buckets_[j * nx_ + i].push_back(triangles_.size());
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

template <std::size_t N>
TriangleObstacles::PlanBox TriangleObstacles::box(const std::array<std::int64_t, N>& ids) const {
  PlanBox b{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
            -std::numeric_limits<double>::max()};
  for (const auto v : ids) {
    const Vec3 p = point(v);
    b = {std::min(b.x0, p[0]), std::min(b.y0, p[1]), std::max(b.x1, p[0]), std::max(b.y1, p[1])};
  }
  return b;
}

std::vector<std::size_t> TriangleObstacles::near(const PlanBox& b) const {
  std::vector<std::size_t> out;
  for (std::size_t j = row(b.y0); j <= row(b.y1); ++j)
    for (std::size_t i = column(b.x0); i <= column(b.x1); ++i)
      out.insert(out.end(), buckets_[j * nx_ + i].begin(), buckets_[j * nx_ + i].end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool TriangleObstacles::crossed_by(const std::array<std::int64_t, 4>& base, const Vec3& apex) const {
  if (buckets_.empty()) return false;
  std::array<Vec3, 4> b{};
  for (int k = 0; k < 4; ++k) b[k] = point(base[k]);
  PlanBox around = box(base);
  around = {std::min(around.x0, apex[0]), std::min(around.y0, apex[1]), std::max(around.x1, apex[0]),
            std::max(around.y1, apex[1])};
  for (const std::size_t t : near(around)) {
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
