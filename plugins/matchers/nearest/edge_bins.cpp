#include "edge_bins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace basinmesh::matching {
namespace {

struct Box {
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  void add(const Vec2& p) {
    x0 = std::min(x0, p[0]);
    y0 = std::min(y0, p[1]);
    x1 = std::max(x1, p[0]);
    y1 = std::max(y1, p[1]);
  }
};

}  // namespace

std::int64_t EdgeBins::column(double x) const {
  return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((x - x0_) / size_)), 0, nx_ - 1);
}
std::int64_t EdgeBins::row(double y) const {
  return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((y - y0_) / size_)), 0, ny_ - 1);
}

EdgeBins::EdgeBins(const GridStack& grids, const std::vector<Vec2>& uv, const std::vector<Vec2>& points) {
  Box path;
  for (const auto& p : points) path.add(p);
  const std::uint32_t ni = grids.ni, nj = grids.nj;
  auto each_edge = [&](auto&& visit) {  // the edges meeting the path's box, with their own boxes
    for (std::uint32_t j = 0; j < nj; ++j)
      for (std::uint32_t i = 0; i < ni; ++i) {
        const std::size_t a = grids.node(i, j);
        for (std::uint64_t d = 0; d < 2; ++d) {
          if (d == 0 ? i + 1 == ni : j + 1 == nj) continue;
          const Vec2& p = uv[a];
          const Vec2& q = uv[d == 0 ? a + 1 : a + ni];
          Box e;
          e.add(p);
          e.add(q);
          if (e.x1 < path.x0 || e.x0 > path.x1 || e.y1 < path.y0 || e.y0 > path.y1) continue;
          visit(2 * static_cast<std::uint64_t>(a) + d, e);
        }
      }
  };
  // Bins about a grid cell wide, at most 1024 a side.
  Box grid;
  for (const auto& p : uv) grid.add(p);
  const double cell = std::sqrt(std::max((grid.x1 - grid.x0) * (grid.y1 - grid.y0), 1e-300) /
                                std::max<double>(1.0, static_cast<double>(ni - 1) * (nj - 1)));
  const double extent = std::max(path.x1 - path.x0, path.y1 - path.y0);
  size_ = std::max({cell, extent / 1024, 1e-300});
  x0_ = path.x0;
  y0_ = path.y0;
  nx_ = static_cast<std::int64_t>(std::floor((path.x1 - path.x0) / size_)) + 1;
  ny_ = static_cast<std::int64_t>(std::floor((path.y1 - path.y0) / size_)) + 1;
  start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  auto bins = [&](const Box& e, auto&& visit) {
    for (std::int64_t r = row(e.y0); r <= row(e.y1); ++r)
      for (std::int64_t c = column(e.x0); c <= column(e.x1); ++c) visit(static_cast<std::size_t>(r * nx_ + c));
  };
  each_edge([&](std::uint64_t, const Box& e) { bins(e, [&](std::size_t b) { ++start_[b + 1]; }); });
  for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  keys_.resize(start_.back());
  std::vector<std::uint64_t> fill(start_.begin(), start_.end() - 1);
  each_edge([&](std::uint64_t key, const Box& e) { bins(e, [&](std::size_t b) { keys_[fill[b]++] = key; }); });
}

std::vector<std::uint64_t> EdgeBins::near(double x0, double y0, double x1, double y1) const {
  std::vector<std::uint64_t> out;
  for (std::int64_t r = row(y0); r <= row(y1); ++r)
    for (std::int64_t c = column(x0); c <= column(x1); ++c) {
      const auto b = static_cast<std::size_t>(r * nx_ + c);
      out.insert(out.end(), keys_.begin() + static_cast<std::ptrdiff_t>(start_[b]),
                 keys_.begin() + static_cast<std::ptrdiff_t>(start_[b + 1]));
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace basinmesh::matching
