#include "laplacian_smoothing.hpp"

#include "horizon_system.hpp"

#include "triangle_locator.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

namespace basinmesh::smoothing {
namespace {

class HorizonSmoother {
 public:
  HorizonSmoother(const GridStack& grids, const UnfoldedHorizon& unfolded, const SmoothSettings& settings)
      : grids_(grids), unfolded_(unfolded), settings_(settings) {
    plan_.uv.reserve(unfolded.xyz.size());
    for (const auto& p : unfolded.xyz) plan_.uv.push_back({p[0], p[1]});
    plan_.triangles = unfolded.triangle_xyz;
    locator_ = std::make_unique<mapping::TriangleLocator>(plan_);
  }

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
      if (unfolded_quads(g)) break;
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
    const std::int32_t block = g.block[v];
    const auto where =
        locator_->locate(target, 1e-9, [&](std::size_t t) { return unfolded_.triangle_block[t] == block; });
    if (!where) return false;
    auto l = where->barycentric;
    double sum = 0;
    for (double& value : l) sum += value = std::max(value, 0.0);
    Vec3 x{0, 0, 0};
    Vec2 uv{0, 0};
    for (int k = 0; k < 3; ++k) {
      const double f = l[k] / sum;
      const Vec3& p = unfolded_.xyz[unfolded_.triangle_xyz[where->triangle][k]];
      const Vec2& q = unfolded_.uv[unfolded_.triangles[where->triangle][k]];
      for (int d = 0; d < 3; ++d) x[d] += f * p[d];
      uv[0] += f * q[0];
      uv[1] += f * q[1];
    }
    g.xyz[v] = x;
    g.uv[v] = uv;
    return true;
  }

  // Every whole quad still convex in plan.
  [[nodiscard]] bool unfolded_quads(const HorizonGrid& g) const {
    for (std::uint32_t j = 0; j + 1 < grids_.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids_.ni; ++i) {
        const auto& walls = g.edge_fault[grids_.node(i, j)];
        if (walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0) continue;
        const std::array<std::pair<std::uint32_t, std::uint32_t>, 4> at{
            {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
        std::array<Vec3, 4> p{};
        for (int k = 0; k < 4; ++k)
          p[k] = copy_xyz(g, grids_.node(at[k].first, at[k].second),
                          node_copy(grids_, g, at[k].first, at[k].second, 2 * k));
        for (int k = 0; k < 4; ++k) {
          const Vec3& o = p[k];
          const Vec3& a = p[(k + 1) % 4];
          const Vec3& b = p[(k + 3) % 4];
          if (!((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]) > 0)) return false;
        }
      }
    return true;
  }

  const GridStack& grids_;
  const UnfoldedHorizon& unfolded_;
  const SmoothSettings& settings_;
  UnfoldedHorizon plan_;  // the horizon's own triangles seen from above
  std::unique_ptr<mapping::TriangleLocator> locator_;
};

}  // namespace

GridStack smooth_laplacian(const GridStack& grids, const SmoothSettings& settings, SmoothReport& report) {
  GridStack out = grids;
  const std::size_t nh = out.horizons.size();
  std::vector<SmoothReport> reports(nh);
  const std::size_t workers = std::clamp<std::size_t>(static_cast<std::size_t>(settings.threads), 1, nh);
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> failure(workers);
  for (std::size_t t = 0; t < workers; ++t)
    pool.emplace_back([&, t] {
      try {
        for (std::size_t h = t; h < nh; h += workers) {
          HorizonSmoother smoother(out, grids.unfolded->horizons[h], settings);
          reports[h] = smoother.run(out.horizons[h]);
        }
      } catch (...) {
        failure[t] = std::current_exception();
      }
    });
  for (auto& thread : pool) thread.join();
  for (const auto& f : failure)
    if (f) std::rethrow_exception(f);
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
