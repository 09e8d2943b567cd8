#include "triangle_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basinmesh::mapping {

TriangleLocator::TriangleLocator(const UnfoldedHorizon& horizon) : h_(horizon) {
  frames_.reserve(h_.triangles.size());
  for (const auto& t : h_.triangles) {
    const Vec2& a = h_.uv[t[0]];
    const double bx = h_.uv[t[1]][0] - a[0], by = h_.uv[t[1]][1] - a[1];
    const double cx = h_.uv[t[2]][0] - a[0], cy = h_.uv[t[2]][1] - a[1];
    const double d = bx * cy - by * cx;
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();  // a degenerate triangle is never located
    frames_.push_back({a, d != 0 ? std::array{cy / d, -cx / d, -by / d, bx / d} : std::array{kNaN, kNaN, kNaN, kNaN}});
  }
  double x1 = -std::numeric_limits<double>::max(), y1 = x1;
  x0_ = y0_ = std::numeric_limits<double>::max();
  for (const auto& p : h_.uv) {
    x0_ = std::min(x0_, p[0]);
    y0_ = std::min(y0_, p[1]);
    x1 = std::max(x1, p[0]);
    y1 = std::max(y1, p[1]);
  }
  const double area = std::max((x1 - x0_) * (y1 - y0_), 1e-300);
  cell_ = std::sqrt(2.0 * area / static_cast<double>(std::max<std::size_t>(h_.triangles.size(), 1)));
  if (!(cell_ > 0)) cell_ = 1;
  nx_ = static_cast<std::size_t>((x1 - x0_) / cell_) + 1;
  ny_ = static_cast<std::size_t>((y1 - y0_) / cell_) + 1;
  std::vector<std::uint32_t> count(nx_ * ny_ + 1, 0);
  auto range = [&](std::size_t t, auto&& visit) {
    double a0 = std::numeric_limits<double>::max(), a1 = -a0, b0 = a0, b1 = -a0;
    for (const auto v : h_.triangles[t]) {
      a0 = std::min(a0, h_.uv[v][0]);
      a1 = std::max(a1, h_.uv[v][0]);
      b0 = std::min(b0, h_.uv[v][1]);
      b1 = std::max(b1, h_.uv[v][1]);
    }
    const auto i0 = static_cast<std::size_t>(std::max(0.0, (a0 - x0_) / cell_));
    const auto i1 = std::min(nx_ - 1, static_cast<std::size_t>(std::max(0.0, (a1 - x0_) / cell_)));
    const auto j0 = static_cast<std::size_t>(std::max(0.0, (b0 - y0_) / cell_));
    const auto j1 = std::min(ny_ - 1, static_cast<std::size_t>(std::max(0.0, (b1 - y0_) / cell_)));
    for (std::size_t j = j0; j <= j1; ++j)
      for (std::size_t i = i0; i <= i1; ++i) visit(j * nx_ + i);
  };
  for (std::size_t t = 0; t < h_.triangles.size(); ++t) range(t, [&](std::size_t b) { ++count[b + 1]; });
  for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
  start_ = count;
  items_.resize(count.back());
  for (std::size_t t = 0; t < h_.triangles.size(); ++t)
    range(t, [&](std::size_t b) { items_[count[b]++] = static_cast<std::uint32_t>(t); });
}

std::array<double, 3> TriangleLocator::barycentric(std::size_t t, const Vec2& p) const {
  const Frame& f = frames_[t];
  const double x = p[0] - f.a[0], y = p[1] - f.a[1];
  const double l1 = f.inverse[0] * x + f.inverse[1] * y;
  const double l2 = f.inverse[2] * x + f.inverse[3] * y;
  return {1.0 - l1 - l2, l1, l2};
}

Vec3 TriangleLocator::position(std::size_t t, const Vec2& p) const {
  auto l = barycentric(t, p);
  double sum = 0;
  for (double& v : l) sum += v = std::max(v, 0.0);
  Vec3 x{0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) x[c] += l[k] / sum * h_.xyz[h_.triangle_xyz[t][k]][c];
  return x;
}

std::optional<Location> TriangleLocator::locate(const Vec2& p, double slack,
                                                const std::function<bool(std::size_t)>& accept) const {
  const double fi = std::floor((p[0] - x0_) / cell_);
  const double fj = std::floor((p[1] - y0_) / cell_);
  std::optional<Location> best;
  double depth = -std::numeric_limits<double>::max();
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const double i = fi + di, j = fj + dj;
      if (i < 0 || j < 0 || i >= static_cast<double>(nx_) || j >= static_cast<double>(ny_)) continue;
      const std::size_t b = static_cast<std::size_t>(j) * nx_ + static_cast<std::size_t>(i);
      for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k) {
        if (accept && !accept(items_[k])) continue;
        const auto l = barycentric(items_[k], p);
        const double m = std::min({l[0], l[1], l[2]});
        if (m > depth || (m == depth && best && items_[k] < best->triangle)) {
          depth = m;
          best = Location{items_[k], l};
        }
      }
      if (di == 0 && dj == 0 && depth >= 0) return best;  // inside a triangle of p's own bucket
    }
  if (!best || depth < -slack) return std::nullopt;
  return best;
}

}  // namespace basinmesh::mapping
