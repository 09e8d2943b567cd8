#include "orthogonality_optimizer.hpp"

#include "horizon_plan.hpp"
#include "orthogonality_objective.hpp"
#include "parallel_horizons.hpp"

#include <basinmesh/optim/steepest_descent.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace basinmesh::optimization {
namespace {

bool next_to_fault(const GridStack& grids, const HorizonGrid& g, std::uint32_t i, std::uint32_t j) {
  for (std::uint32_t jj = j ? j - 1 : 0; jj <= std::min(j + 1, grids.nj - 1); ++jj)
    for (std::uint32_t ii = i ? i - 1 : 0; ii <= std::min(i + 1, grids.ni - 1); ++ii)
      if (g.flags[grids.node(ii, jj)] & kFaultPath) return true;
  return false;
}

double corner_angle(const Vec3& o, const Vec3& a, const Vec3& b) {
  const Vec3 u{a[0] - o[0], a[1] - o[1], a[2] - o[2]}, w{b[0] - o[0], b[1] - o[1], b[2] - o[2]};
  const double c = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) /
                   std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

// The nodes that may move: not on the border, a fault path or a split, and at most `reach` rings
// from a quad whose orthogonality (analyzers.quality's: worst corner, 1 - |theta - 90deg| / 90deg)
// is below `threshold`. Far from every bent quad there is nothing to straighten, and moving the
// nodes there would only cost time and columns.
std::vector<std::uint8_t> free_nodes(const GridStack& grids, const HorizonGrid& g, const OrthogonalitySettings& s) {
  const std::uint32_t ni = grids.ni, nj = grids.nj;
  std::vector<int> rings(grids.nodes_per_horizon(), -1);  // distance to a bent quad, -1: farther than reach
  for (std::uint32_t j = 0; j + 1 < nj; ++j)
    for (std::uint32_t i = 0; i + 1 < ni; ++i) {
      const auto& walls = g.edge_fault[grids.node(i, j)];
      if (walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0) continue;
      const std::array<Vec3, 4> p = smoothing::quad_corners(grids, g, i, j);
      double q = 1;
      for (int k = 0; k < 4; ++k)
        q = std::min(q, 1 - std::abs(corner_angle(p[k], p[(k + 1) % 4], p[(k + 3) % 4]) - std::numbers::pi / 2) /
                                (std::numbers::pi / 2));
      if (q < s.threshold)
        for (std::uint32_t c = 0; c < 4; ++c) rings[grids.node(i + (c == 1 || c == 2), j + (c >= 2))] = 0;
    }
  for (int r = 1; r <= s.reach; ++r)
    for (std::uint32_t j = 0; j < nj; ++j)
      for (std::uint32_t i = 0; i < ni; ++i) {
        if (rings[grids.node(i, j)] >= 0) continue;
        for (std::uint32_t jj = j ? j - 1 : 0; jj <= std::min(j + 1, nj - 1) && rings[grids.node(i, j)] < 0; ++jj)
          for (std::uint32_t ii = i ? i - 1 : 0; ii <= std::min(i + 1, ni - 1); ++ii)
            if (rings[grids.node(ii, jj)] == r - 1) {
              rings[grids.node(i, j)] = r;
              break;
            }
      }
  std::vector<std::uint8_t> free(grids.nodes_per_horizon(), 0);
  for (std::uint32_t j = 0; j < nj; ++j)
    for (std::uint32_t i = 0; i < ni; ++i) {
      const std::size_t v = grids.node(i, j);
      free[v] = rings[v] >= 0 && !(g.flags[v] & (kBorder | kFaultPath | kCorner | kRigid)) &&
                (s.free_fault_neighbours || !next_to_fault(grids, g, i, j));
    }
  return free;
}

OrthogonalityReport optimize_horizon(const GridStack& grids, const UnfoldedHorizon& unfolded, HorizonGrid& g,
                                     const OrthogonalitySettings& settings) {
  OrthogonalityReport report;
  OrthogonalityObjective objective(grids, g, free_nodes(grids, g, settings), settings.stiffness, settings.exponent);
  const auto& nodes = objective.nodes();
  report.free = nodes.size();
  if (nodes.empty()) return report;
  const smoothing::HorizonPlan plan(unfolded);
  // Linearised at the nodes' own positions: the objective is exact there.
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Vec3& p = g.xyz[nodes[k]];
    const auto landing = plan.land(g.block[nodes[k]], {p[0], p[1]});
    objective.linearise(k, p, landing ? landing->slope : Vec2{0, 0});
  }
  std::vector<double> z = objective.variables();
  double current = objective.value(z);
  report.before = report.after = objective.corner_sum(z);
  if (!std::isfinite(current)) return report;  // folded already: leave it to the assembler's checks
  optim::DescentSettings descent;
  descent.max_iterations = settings.max_iterations;
  double rho = objective.step_scale();
  for (int round = 0; round < settings.rounds; ++round) {
    const optim::DescentResult d = optim::steepest_descent(objective, z, rho, descent);
    report.iterations += static_cast<std::size_t>(d.iterations);
    report.halvings += static_cast<std::size_t>(d.halvings);
    if (d.iterations == 0) break;
    rho = d.step;
    // Land every node on the horizon; one that would leave its block stays where it was.
    const std::vector<Vec3> old_xyz = g.xyz;
    const std::vector<Vec2> old_uv = g.uv;
    std::vector<Vec2> slope(nodes.size());
    std::size_t kept = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const std::size_t v = nodes[k];
      const auto landing = plan.land(g.block[v], {z[2 * k], z[2 * k + 1]});
      if (landing) {
        g.xyz[v] = landing->xyz;
        g.uv[v] = landing->uv;
        slope[k] = landing->slope;
      } else {
        ++kept;
        const auto here = plan.land(g.block[v], {g.xyz[v][0], g.xyz[v][1]});
        slope[k] = here ? here->slope : Vec2{0, 0};
      }
    }
    OrthogonalityObjective landed = objective;
    for (std::size_t k = 0; k < nodes.size(); ++k) landed.linearise(k, g.xyz[nodes[k]], slope[k]);
    const std::vector<double> exact = landed.variables();
    const double value = landed.value(exact);
    if (!(value < current)) {  // folded, or worse once on the horizon: undo the round
      g.xyz = old_xyz;
      g.uv = old_uv;
      ++report.undone;
      break;
    }
    report.kept += kept;
    current = value;
    objective = std::move(landed);
    z = exact;
    report.after = objective.corner_sum(z);
  }
  return report;
}

}  // namespace

GridStack optimize_orthogonality(const GridStack& grids, const OrthogonalitySettings& settings,
                                 OrthogonalityReport& report) {
  GridStack out = grids;
  const std::size_t nh = out.horizons.size();
  std::vector<OrthogonalityReport> reports(nh);
  smoothing::parallel_horizons(nh, settings.threads, [&](std::size_t h) {
    reports[h] = optimize_horizon(out, grids.unfolded->horizons[h], out.horizons[h], settings);
  });
  for (const auto& r : reports) {  // merged in horizon order: the same whatever the thread count
    report.free += r.free;
    report.iterations += r.iterations;
    report.halvings += r.halvings;
    report.kept += r.kept;
    report.undone += r.undone;
    report.before += r.before;
    report.after += r.after;
  }
  return out;
}

}  // namespace basinmesh::optimization
