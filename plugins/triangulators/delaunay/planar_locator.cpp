#include "planar_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basinmesh::delaunay {

PlanarLocator::PlanarLocator(std::span<const double> points, std::span<const std::int32_t> triangles)
    : points_(points), triangles_(triangles) {
  std::array<double, 2> hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  lo_ = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; 2 * i + 1 < points.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      lo_[k] = std::min(lo_[k], points[2 * i + k]);
      hi[k] = std::max(hi[k], points[2 * i + k]);
    }
  const std::size_t count = triangles.size() / 3;
  if (count == 0) return;
  // About one triangle per cell, the cells as square as the box allows.
  const double width = std::max(hi[0] - lo_[0], 1e-300), height = std::max(hi[1] - lo_[1], 1e-300);
  const double side = std::sqrt(width * height / static_cast<double>(count));
  cells_ = {std::clamp<std::size_t>(static_cast<std::size_t>(width / side), 1, 1U << 14),
            std::clamp<std::size_t>(static_cast<std::size_t>(height / side), 1, 1U << 14)};
  size_ = {width / static_cast<double>(cells_[0]), height / static_cast<double>(cells_[1])};
  start_.assign(cells_[0] * cells_[1] + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t t = 0; t < count; ++t) {
      std::array<std::size_t, 2> from{cells_[0], cells_[1]}, to{0, 0};
      for (int k = 0; k < 3; ++k)
        for (int axis = 0; axis < 2; ++axis) {
          const std::size_t c = cell(points[2 * static_cast<std::size_t>(triangles[3 * t + k]) + axis], axis);
          from[axis] = std::min(from[axis], c);
          to[axis] = std::max(to[axis], c);
        }
      for (std::size_t j = from[1]; j <= to[1]; ++j)
        for (std::size_t i = from[0]; i <= to[0]; ++i) {
          const std::size_t b = j * cells_[0] + i;
          if (pass == 0)
            ++start_[b + 1];
          else
            items_[fill[b]++] = static_cast<std::int32_t>(t);
        }
    }
    if (pass == 0) {
      for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
      items_.resize(start_.back());
    }
  }
}

std::size_t PlanarLocator::cell(double v, int axis) const {
  const double c = std::floor((v - lo_[axis]) / size_[axis]);
  return static_cast<std::size_t>(std::clamp(c, 0.0, static_cast<double>(cells_[axis] - 1)));
}

PlanarLocator::Hit PlanarLocator::locate(const Vec2& p, bool nearest) const {
  if (start_.empty()) return {};
  const auto at = [&](std::int32_t id) {
    return Vec2{points_[2 * static_cast<std::size_t>(id)], points_[2 * static_cast<std::size_t>(id) + 1]};
  };
  Hit best;
  double best_low = -std::numeric_limits<double>::infinity();
  const std::size_t ci = cell(p[0], 0), cj = cell(p[1], 1);
  // The point's cell; with `nearest` and nothing found, the rings of cells around it, up to 3.
  for (std::size_t ring = 0; ring <= (nearest ? 3U : 0U) && best.triangle < 0; ++ring)
    for (std::size_t j = cj - std::min(cj, ring); j <= std::min(cj + ring, cells_[1] - 1); ++j)
      for (std::size_t i = ci - std::min(ci, ring); i <= std::min(ci + ring, cells_[0] - 1); ++i) {
        if (std::max(i > ci ? i - ci : ci - i, j > cj ? j - cj : cj - j) != ring) continue;  // this ring only
        const std::size_t b = j * cells_[0] + i;
        for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) {
          const std::int32_t* v = &triangles_[3 * static_cast<std::size_t>(items_[k])];
          const Vec2 a = at(v[0]), q = at(v[1]), c = at(v[2]);
          if ((q[0] - a[0]) * (c[1] - a[1]) == (q[1] - a[1]) * (c[0] - a[0])) continue;  // flat
          const auto [la, lb, lc] = barycentric(a, q, c, p);
          constexpr double kSlack = -1e-12;  // a point on an edge, up to rounding, is in
          if (la >= kSlack && lb >= kSlack && lc >= kSlack) return {items_[k], {la, lb, lc}};
          if (const double low = std::min({la, lb, lc}); nearest && low > best_low) {
            best_low = low;
            best = {items_[k], {la, lb, lc}};
          }
        }
      }
  return best;
}

double PlanarLocator::interpolate(const Vec2& p, std::span<const double> values, bool nearest) const {
  const Hit hit = locate(p, nearest);
  if (hit.triangle < 0) return std::nan("");
  const std::int32_t* v = &triangles_[3 * static_cast<std::size_t>(hit.triangle)];
  return hit.weights[0] * values[v[0]] + hit.weights[1] * values[v[1]] + hit.weights[2] * values[v[2]];
}

}  // namespace basinmesh::delaunay
