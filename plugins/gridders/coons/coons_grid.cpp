#include "coons_grid.hpp"

#include <basinmesh/data/plane.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace basinmesh::gridding {

using plane::cross;

std::vector<Vec2> sample_side(const Polyline2& border, std::size_t a, std::size_t b, std::uint32_t n) {
  const auto& p = border.points;
  const std::size_t m = p.size();
  std::vector<Vec2> run;
  for (std::size_t k = a;; k = (k + 1) % m) {
    run.push_back(p[k]);
    if (k == b) break;
  }
  std::vector<double> s(run.size(), 0.0);
  for (std::size_t k = 1; k < run.size(); ++k)
    s[k] = s[k - 1] + std::hypot(run[k][0] - run[k - 1][0], run[k][1] - run[k - 1][1]);
  std::vector<Vec2> out(n);
  std::size_t seg = 1;
  for (std::uint32_t q = 0; q < n; ++q) {
    const double target = s.back() * q / (n - 1);
    while (seg + 1 < run.size() && s[seg] < target) ++seg;
    const double span = s[seg] - s[seg - 1];
    const double f = span > 0 ? std::clamp((target - s[seg - 1]) / span, 0.0, 1.0) : 0.0;
    out[q] = {run[seg - 1][0] + f * (run[seg][0] - run[seg - 1][0]),
              run[seg - 1][1] + f * (run[seg][1] - run[seg - 1][1])};
  }
  out.front() = run.front();  // corners exactly
  out.back() = run.back();
  return out;
}

GridStack coons_grids(const std::shared_ptr<const UnfoldedModel>& unfolded, const CoonsSettings& settings) {
  GridStack out;
  out.ni = settings.cells_i + 1;
  out.nj = settings.cells_j + 1;
  out.model = unfolded->model;
  out.unfolded = unfolded;
  const std::uint32_t ni = out.ni;
  const std::uint32_t nj = out.nj;
  for (std::size_t h = 0; h < unfolded->horizons.size(); ++h) {
    const UnfoldedHorizon& u = unfolded->horizons[h];
    const auto& c = u.border_corners;
    const auto south = sample_side(u.border, c[0], c[1], ni);
    const auto east = sample_side(u.border, c[1], c[2], nj);
    auto north = sample_side(u.border, c[2], c[3], ni);  // the border walks NE -> NW
    std::reverse(north.begin(), north.end());
    auto west = sample_side(u.border, c[3], c[0], nj);
    std::reverse(west.begin(), west.end());
    HorizonGrid& g = out.horizons.emplace_back();
    g.uv.resize(out.nodes_per_horizon());
    g.flags.assign(out.nodes_per_horizon(), 0);
    g.edge_fault.assign(out.nodes_per_horizon(), {-1, -1, -1, -1});
    const Vec2& p00 = south.front();
    const Vec2& p10 = south.back();
    const Vec2& p11 = north.back();
    const Vec2& p01 = north.front();
    for (std::uint32_t j = 0; j < nj; ++j) {
      const double v = static_cast<double>(j) / (nj - 1);
      for (std::uint32_t i = 0; i < ni; ++i) {
        const double s = static_cast<double>(i) / (ni - 1);
        Vec2 p{};
        for (int d = 0; d < 2; ++d)
          p[d] = (1 - v) * south[i][d] + v * north[i][d] + (1 - s) * west[j][d] + s * east[j][d] -
                 ((1 - s) * (1 - v) * p00[d] + s * (1 - v) * p10[d] + s * v * p11[d] + (1 - s) * v * p01[d]);
        const std::size_t n = out.node(i, j);
        if (i == 0 || j == 0 || i == ni - 1 || j == nj - 1) {
          g.flags[n] |= kBorder;
          p = j == 0 ? south[i] : j == nj - 1 ? north[i] : i == 0 ? west[j] : east[j];
        }
        if ((i == 0 || i == ni - 1) && (j == 0 || j == nj - 1)) g.flags[n] |= kCorner;
        g.uv[n] = p;
      }
    }
    for (std::uint32_t j = 0; j + 1 < nj; ++j)
      for (std::uint32_t i = 0; i + 1 < ni; ++i) {
        const Vec2& a = g.uv[out.node(i, j)];
        const Vec2& b = g.uv[out.node(i + 1, j)];
        const Vec2& cc = g.uv[out.node(i + 1, j + 1)];
        const Vec2& d = g.uv[out.node(i, j + 1)];
        if (!(cross(a, b, d) > 0 && cross(b, cc, a) > 0 && cross(cc, d, b) > 0 && cross(d, a, cc) > 0)) {
          char where[160];
          std::snprintf(where, sizeof where, "quad (%u,%u) at uv (%.6g, %.6g)", i, j, a[0], a[1]);
          throw std::invalid_argument("horizon " + out.model->horizons[h].name + ": the Coons grid folds: " + where +
                                      " is not a convex quadrilateral (a strongly non-convex border?)");
        }
      }
  }
  return out;
}

}  // namespace basinmesh::gridding
