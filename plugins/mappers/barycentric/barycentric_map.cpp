#include "barycentric_map.hpp"

#include "triangle_locator.hpp"

#include <algorithm>
#include <stdexcept>

namespace basinmesh::mapping {
namespace {

constexpr std::array<std::array<int, 2>, 8> kDirection{
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

// A node's sectors step into a side only by a hair: far below any triangle, far above rounding.
constexpr double kNudge = 1e-7;

Vec3 evaluate(const UnfoldedHorizon& h, const TriangleLocator& locator, std::size_t t, const Vec2& p) {
  auto l = locator.barycentric(t, p);
  double sum = 0;
  for (double& v : l) sum += v = std::max(v, 0.0);
  Vec3 x{0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 3; ++c) x[c] += l[k] / sum * h.xyz[h.triangle_xyz[t][k]][c];
  return x;
}

}  // namespace

GridStack map_to_3d(const GridStack& grids, MapReport& report) {
  GridStack out = grids;
  for (std::size_t hi = 0; hi < out.horizons.size(); ++hi) {
    HorizonGrid& g = out.horizons[hi];
    const UnfoldedHorizon& h = grids.unfolded->horizons[hi];
    const TriangleLocator locator(h);
    const std::string& name = grids.model->horizons[hi].name;
    g.xyz.assign(out.nodes_per_horizon(), Vec3{0, 0, 0});
    g.block.assign(out.nodes_per_horizon(), -1);
    g.splits.clear();
    for (std::uint32_t j = 0; j < out.nj; ++j)
      for (std::uint32_t i = 0; i < out.ni; ++i) {
        const std::size_t n = out.node(i, j);
        const Vec2& p = g.uv[n];
        const std::uint8_t copies = node_copy_count(out, g, i, j);
        for (std::uint8_t c = 0; c < copies; ++c) {
          Vec2 q = p;
          if (copies > 1) {  // step into a sector of this copy's side
            int s = 0;
            while (s < 8) {
              const int i1 = static_cast<int>(i) + kDirection[s][0], j1 = static_cast<int>(j) + kDirection[s][1];
              const int i2 = static_cast<int>(i) + kDirection[(s + 1) % 8][0];
              const int j2 = static_cast<int>(j) + kDirection[(s + 1) % 8][1];
              const bool inside = i1 >= 0 && j1 >= 0 && i2 >= 0 && j2 >= 0 && i1 < static_cast<int>(out.ni) &&
                                  i2 < static_cast<int>(out.ni) && j1 < static_cast<int>(out.nj) &&
                                  j2 < static_cast<int>(out.nj);
              if (inside && node_copy(out, g, i, j, s) == c) {
                const Vec2& a = g.uv[out.node(static_cast<std::uint32_t>(i1), static_cast<std::uint32_t>(j1))];
                const Vec2& b = g.uv[out.node(static_cast<std::uint32_t>(i2), static_cast<std::uint32_t>(j2))];
                q = {p[0] + kNudge * (0.5 * (a[0] + b[0]) - p[0]), p[1] + kNudge * (0.5 * (a[1] + b[1]) - p[1])};
                break;
              }
              ++s;
            }
          }
          const auto where = locator.locate(q, 1e-6);
          if (!where) {
            char buffer[160];
            std::snprintf(buffer, sizeof buffer,
                          ": grid node (%u,%u) at uv (%.9g, %.9g) lies outside the unfolded horizon", i, j, p[0], p[1]);
            throw std::invalid_argument("horizon " + name + buffer);
          }
          const Vec3 x = evaluate(h, locator, where->triangle, p);
          const std::int32_t block = h.triangle_block[where->triangle];
          if (c == 0) {
            g.xyz[n] = x;
            g.block[n] = block;
          } else {
            g.splits.push_back({static_cast<std::uint32_t>(n), c, x, block});
            ++report.split;
          }
        }
        ++report.nodes;
      }
  }
  return out;
}

}  // namespace basinmesh::mapping
