#include "laplacian_smoothing.hpp"

#include <basinmesh/parallel.hpp>
#include "horizon_plan.hpp"
#include "horizon_system.hpp"

#include <algorithm>
#include <cmath>

namespace basinmesh::smoothing {
namespace {

class HorizonSmoother {
 public:
  HorizonSmoother(const GridStack& grids, const UnfoldedHorizon& unfolded, const SmoothSettings& settings)
      : grids_(grids), plan_(unfolded), settings_(settings) {}

  SmoothReport run(HorizonGrid& g) {
    SmoothReport report;
    const HorizonSystem system = horizon_system(grids_, g, settings_);
    report.negative_weights = system.negative_weights;
    if (system.unknowns == 0) return report;
    const GridField x = solve_system(system, settings_, report);
    // Put every moved node back on its horizon, halving the step while a quad folds.
    std::vector<Vec3> old_xyz = g.xyz;
    std::vector<Vec2> old_uv = g.uv;
    for (double step = 1.0;; step *= 0.5) {
      report.kept = 0;
      for (std::uint32_t j = 0; j < grids_.nj; ++j)
        for (std::uint32_t i = 0; i < grids_.ni; ++i) {
          const std::size_t v = grids_.node(i, j), at = system.stencil.at(i, j);
          if (!system.stencil.free[at]) continue;
          const Vec2 target{old_xyz[v][0] + step * (x[at][0] - old_xyz[v][0]),
                            old_xyz[v][1] + step * (x[at][1] - old_xyz[v][1])};
          if (!put_back(g, v, target)) {
            g.xyz[v] = old_xyz[v];
            g.uv[v] = old_uv[v];
            ++report.kept;
          }
        }
      if (unfolded_in_plan(grids_, g)) break;
      ++report.backtracks;
      if (report.backtracks > 8) {  // give up on this horizon: leave it as it was
        g.xyz = old_xyz;
        g.uv = old_uv;
        return report;
      }
    }
    report.moved = system.unknowns - report.kept;
    return report;
  }

 private:
  // Straight above or below `target`, on the horizon's triangles of the node's own block.
  bool put_back(HorizonGrid& g, std::size_t v, const Vec2& target) const {
    const auto landing = plan_.land(g.block[v], target);
    if (!landing) return false;
    g.xyz[v] = landing->xyz;
    g.uv[v] = landing->uv;
    return true;
  }

  const GridStack& grids_;
  const HorizonPlan plan_;
  const SmoothSettings& settings_;
};

}  // namespace

GridStack smooth_laplacian(const GridStack& grids, const SmoothSettings& settings, SmoothReport& report) {
  GridStack out = grids;
  const std::size_t nh = out.horizons.size();
  std::vector<SmoothReport> reports(nh);
  const LargeBlockReuse reuse;  // each thread's horizons after its first take the pages it freed
  parallel_for(nh, settings.threads, [&](std::size_t h) {
    HorizonSmoother smoother(out, grids.unfolded->horizons[h], settings);
    reports[h] = smoother.run(out.horizons[h]);
  });
  for (const auto& r : reports) {  // merged in horizon order: the same whatever the thread count
    report.moved += r.moved;
    report.negative_weights += r.negative_weights;
    report.kept += r.kept;
    report.backtracks += r.backtracks;
    report.iterations += r.iterations;
    report.fallbacks += r.fallbacks;
    report.residual = std::max(report.residual, r.residual);
  }
  return out;
}

}  // namespace basinmesh::smoothing
