#pragma once
// A test horizon for the smoother's solvers (tests and benchmarks): an ni x nj grid of spacing
// h on a gently curved surface, every interior node jittered by up to `jitter` h with a fixed
// seed (small enough to stay unfolded), the border fixed and, as fault paths do, a few interior
// polylines of fixed nodes (with their neighbours, which the smoother fixes too).
#include <basinmesh/data/grid_stack.hpp>

#include <cmath>
#include <cstdint>

namespace basinmesh::testing {

// A uniform double in [-1, 1) from a counter: the same on every platform, unlike std:: distributions.
inline double jitter_of(std::uint64_t key) {
  std::uint64_t z = key + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  z ^= z >> 31U;
  return static_cast<double>(z >> 11U) * 0x1.0p-52 - 1.0;
}

inline GridStack jittered_grid(std::uint32_t ni, std::uint32_t nj, double jitter = 0.3, bool fault_paths = true,
                               std::uint64_t seed = 7) {
  GridStack grids;
  grids.ni = ni;
  grids.nj = nj;
  const double h = 10.0;
  HorizonGrid g;
  const std::size_t n = grids.nodes_per_horizon();
  g.uv.resize(n);
  g.xyz.resize(n);
  g.flags.assign(n, 0);
  g.edge_fault.assign(n, {-1, -1, -1, -1});
  g.block.assign(n, 0);
  for (std::uint32_t j = 0; j < nj; ++j)
    for (std::uint32_t i = 0; i < ni; ++i) {
      const std::size_t v = grids.node(i, j);
      const bool border = i == 0 || j == 0 || i + 1 == ni || j + 1 == nj;
      const double dx = border ? 0 : jitter * jitter_of(seed * 0x100000000ULL + 2 * v);
      const double dy = border ? 0 : jitter * jitter_of(seed * 0x100000000ULL + 2 * v + 1);
      const double x = (i + dx) * h, y = (j + dy) * h;
      g.uv[v] = {x, y};
      g.xyz[v] = {x, y, -1000 + 0.02 * h * ni * std::sin(x / (h * ni) * 3.0) * std::cos(y / (h * nj) * 2.0)};
      if (border) g.flags[v] |= kBorder;
    }
  if (fault_paths) {  // two staircase polylines across the interior
    auto path = [&](double i0, double j0, double i1, double j1) {
      const int steps = static_cast<int>(2 * std::max(std::abs(i1 - i0) * ni, std::abs(j1 - j0) * nj)) + 1;
      for (int s = 0; s <= steps; ++s) {
        const double t = static_cast<double>(s) / steps;
        const auto i = static_cast<std::uint32_t>(std::lround((i0 + t * (i1 - i0)) * (ni - 1)));
        const auto j = static_cast<std::uint32_t>(std::lround((j0 + t * (j1 - j0)) * (nj - 1)));
        g.flags[grids.node(i, j)] |= kFaultPath;
      }
    };
    path(0.2, 0.3, 0.7, 0.8);
    path(0.55, 0.1, 0.9, 0.45);
  }
  grids.horizons.push_back(std::move(g));
  return grids;
}

}  // namespace basinmesh::testing
