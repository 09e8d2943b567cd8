#include "orthogonality_optimizer.hpp"

#include <basinmesh/parallel.hpp>
#include "horizon_plan.hpp"
#include "orthogonality_objective.hpp"
#include "worst_quads.hpp"

#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/data/grid_quality.hpp>
#include <basinmesh/data/quality_report.hpp>
#include <basinmesh/optim/steepest_descent.hpp>

#include <algorithm>
#include <cmath>

namespace basinmesh::optimization {
namespace {

// Quads whose orthogonality is within this share of the way from the stack's worst to 1, and
// column cells whose scaled Jacobian is within kHeldCell of the objective's floor, keep their
// corners where they are.
constexpr double kHeldMargin = 0.1;
constexpr double kHeldCell = 0.05;

// The grid measures analyzers.quality reports that the guard keeps from getting worse.
struct Measures {
  double orthogonality_min, orthogonality_p5, orthogonality_mean, tilt_mean, tilt_p95;
  std::size_t quads, edges;
  std::int64_t below = 0, past = 0;  // quads below, edges above, the `than` measures' P5 and P95
};
Measures measures(const GridStack& grids, const Measures* than = nullptr) {
  const GridQuality q = grid_quality(grids);
  const MetricSummary o = QualityReport::summarize(q.orthogonality, 0, 1, 1);
  const MetricSummary t = QualityReport::summarize(q.column_tilt, 0, 90, 1);
  Measures m{o.min, o.p5, o.mean, t.mean, t.p95, o.count, t.count};
  const Measures& bounds = than ? *than : m;
  m.below = std::count_if(q.orthogonality.begin(), q.orthogonality.end(),
                          [&](double x) { return x < bounds.orthogonality_p5; });
  m.past = std::count_if(q.column_tilt.begin(), q.column_tilt.end(), [&](double x) { return x > bounds.tilt_p95; });
  return m;
}
bool no_worse(const Measures& a, const Measures& than) {
  return a.orthogonality_min >= than.orthogonality_min && a.orthogonality_p5 >= than.orthogonality_p5 &&
         a.orthogonality_mean >= than.orthogonality_mean && a.tilt_mean <= than.tilt_mean &&
         a.tilt_p95 <= than.tilt_p95;
}

// The nodes of a horizon either step may move: interior, not on a fault path, and beside one only
// if the settings free those.
std::vector<std::uint8_t> movable_nodes(const GridStack& grids, const HorizonGrid& g, const OrthogonalitySettings& s) {
  std::vector<std::uint8_t> movable(grids.nodes_per_horizon(), 0);
  for (std::uint32_t j = 0; j < grids.nj; ++j)
    for (std::uint32_t i = 0; i < grids.ni; ++i)
      movable[grids.node(i, j)] = !(g.flags[grids.node(i, j)] & (kBorder | kFaultPath | kCorner | kRigid)) &&
                                  (s.free_fault_neighbours || !smoothing::next_to_fault_path(grids, g, i, j));
  return movable;
}

// Horizon h's nodes that may move: interior, not on a fault path, and at most `reach` rings from
// a quad whose orthogonality is below `threshold` or from a node whose column edge up or down
// tilts more than `tilt_threshold` (far from all of those there is nothing to straighten); and
// not a corner of a quad whose orthogonality is below `held`, the stack's worst and those close
// to it, which the objective keeps from getting worse (a node of one would stop the descent as
// soon as the descent's direction bent that quad further).
std::vector<std::uint8_t> free_nodes(const GridStack& grids, std::size_t h, const std::vector<double>& quality,
                                     double held, const OrthogonalitySettings& s) {
  const HorizonGrid& g = grids.horizons[h];
  const std::uint32_t ni = grids.ni, nj = grids.nj;
  std::vector<int> rings(grids.nodes_per_horizon(), -1);  // distance to something off, -1: farther than reach
  std::vector<std::uint8_t> hold(grids.nodes_per_horizon(), 0);
  for (std::uint32_t j = 0; j + 1 < nj; ++j)
    for (std::uint32_t i = 0; i + 1 < ni; ++i) {
      const double q = quality[grids.node(i, j)];
      for (std::uint32_t c = 0; c < 4; ++c) {
        const std::size_t v = grids.node(i + (c == 1 || c == 2), j + (c >= 2));
        if (q < s.threshold) rings[v] = 0;
        if (q < held) hold[v] = 1;
      }
    }
  // Column cells above and below, as the objective sees them.
  for (const std::size_t upper : {h - 1, h}) {
    if (upper + 1 >= grids.horizons.size() || upper >= grids.horizons.size()) continue;  // h - 1 wraps for h = 0
    for (std::uint32_t j = 0; j + 1 < nj; ++j)
      for (std::uint32_t i = 0; i + 1 < ni; ++i) {
        const auto cell = column_cell(grids, upper, i, j);
        if (!cell) continue;
        const double q = scaled_jacobian(CellType::hexahedron, *cell);
        if (q > 0 && q < OrthogonalityObjective::kCellFloor + kHeldCell)
          for (std::uint32_t c = 0; c < 4; ++c) hold[grids.node(i + (c == 1 || c == 2), j + (c >= 2))] = 1;
      }
  }
  if (s.verticality > 0)
    for (const std::size_t other : {h - 1, h + 1}) {
      if (other >= grids.horizons.size()) continue;  // h - 1 wraps for h = 0
      for (std::size_t v = 0; v < rings.size(); ++v)
        if (tilt_degrees(g.xyz[v], grids.horizons[other].xyz[v]) > s.tilt_threshold) rings[v] = 0;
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
  std::vector<std::uint8_t> free = movable_nodes(grids, g, s);
  for (std::size_t v = 0; v < free.size(); ++v) free[v] = free[v] && rings[v] >= 0 && !hold[v];
  return free;
}

// The descent of the header on `out`, in rounds.
void descend(GridStack& out, const OrthogonalitySettings& settings, const Measures& input, bool bounded,
             std::vector<std::unique_ptr<smoothing::HorizonPlan>>& plans, OrthogonalityReport& report) {
  const std::size_t nh = out.horizons.size();
  std::vector<std::vector<double>> quality(nh);
  parallel_for(nh, settings.threads,
               [&](std::size_t h) { quality[h] = whole_quad_orthogonality(out, out.horizons[h]); });
  double worst = 1;
  for (const auto& q : quality) worst = std::min(worst, *std::min_element(q.begin(), q.end()));
  const double held = worst + kHeldMargin * (1 - worst);
  std::vector<std::vector<std::uint8_t>> free(nh);
  parallel_for(nh, settings.threads, [&](std::size_t h) { free[h] = free_nodes(out, h, quality[h], held, settings); });
  OrthogonalityObjective objective(
      out, free,
      {settings.exponent, settings.epsilon, settings.verticality, settings.stiffness, settings.threads,
       settings.tilt_epsilon, settings.per_quad, bounded ? input.orthogonality_p5 : 0, bounded ? input.tilt_p95 : 90});
  const auto& nodes = objective.nodes();
  report.free = nodes.size();
  if (nodes.empty()) return;
  std::vector<std::size_t> first(nh + 1, nodes.size());  // horizon h's nodes: [first[h], first[h + 1])
  for (std::size_t k = nodes.size(); k-- > 0;) first[nodes[k].horizon] = k;
  for (std::size_t h = nh; h-- > 0;) first[h] = std::min(first[h], first[h + 1]);
  // Every node landed at plan position xy (or left where it is when that leaves its block), and the
  // objective linearised there; returns the landings refused. At the start (move false) the nodes
  // stay exactly where they are and only the slopes under them are found.
  std::vector<Vec2> slope(nodes.size());
  auto linearise = [&] {
    for (std::size_t k = 0; k < nodes.size(); ++k)
      objective.linearise(k, out.horizons[nodes[k].horizon].xyz[nodes[k].node], slope[k]);
  };
  auto land = [&](const std::vector<double>& z, bool move) {
    std::vector<std::size_t> kept(nh, 0);
    parallel_for(nh, settings.threads, [&](std::size_t h) {
      if (first[h] == first[h + 1]) return;
      if (!plans[h]) plans[h] = std::make_unique<smoothing::HorizonPlan>(out.unfolded->horizons[h]);
      HorizonGrid& g = out.horizons[h];
      for (std::size_t k = first[h]; k < first[h + 1]; ++k) {
        const std::size_t v = nodes[k].node;
        auto landing = plans[h]->land(g.block[v], {z[2 * k], z[2 * k + 1]});
        if (landing && move) {
          g.xyz[v] = landing->xyz;
          g.uv[v] = landing->uv;
        } else if (!landing) {
          ++kept[h];
          landing = plans[h]->land(g.block[v], {g.xyz[v][0], g.xyz[v][1]});
        }
        slope[k] = landing ? landing->slope : Vec2{0, 0};
      }
    });
    linearise();
    std::size_t sum = 0;
    for (const std::size_t n : kept) sum += n;
    return sum;
  };
  land(objective.variables(), false);
  std::vector<double> z = objective.variables();
  double current = objective.value(z);
  const auto before = objective.terms(z);
  report.corners_before = report.corners_after = before.corners;
  report.columns_before = report.columns_after = before.columns;
  if (!std::isfinite(current)) return;  // folded already: left to the assembler's checks
  optim::DescentSettings descent;
  descent.max_iterations = settings.max_iterations;
  double rho = objective.step_scale();
  // The free nodes' state, to go back to: positions, reference positions, slopes, variables.
  struct State {
    std::vector<Vec3> xyz;
    std::vector<Vec2> uv, slope;
    std::vector<double> z;
  };
  auto save = [&] {
    State state{std::vector<Vec3>(nodes.size()), std::vector<Vec2>(nodes.size()), slope, z};
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const HorizonGrid& g = out.horizons[nodes[k].horizon];
      state.xyz[k] = g.xyz[nodes[k].node];
      state.uv[k] = g.uv[nodes[k].node];
    }
    return state;
  };
  auto restore = [&](const State& state) {
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      HorizonGrid& g = out.horizons[nodes[k].horizon];
      g.xyz[nodes[k].node] = state.xyz[k];
      g.uv[nodes[k].node] = state.uv[k];
    }
    slope = state.slope;
    linearise();
    z = state.z;
  };
  // The guard's choice: the last round whose stack no grid measure finds worse than the input.
  State chosen = settings.guard ? save() : State{};
  int rounds = 0, chosen_round = 0;
  for (int round = 0; round < settings.rounds; ++round) {
    const State before_round = save();
    const optim::DescentResult d = optim::steepest_descent(objective, z, rho, descent);
    report.iterations += static_cast<std::size_t>(d.iterations);
    report.halvings += static_cast<std::size_t>(d.halvings);
    report.holds += static_cast<std::size_t>(d.holds);
    if (d.iterations == 0) break;
    rho = d.step;
    const std::size_t kept = land(z, true);
    const std::vector<double> exact = objective.variables();
    const double value = objective.value(exact);
    if (!(value < current)) {  // folded, or worse once on the horizons: undo the round
      restore(before_round);
      ++report.undone;
      break;
    }
    report.kept += kept;
    current = value;
    z = exact;
    ++rounds;
    if (settings.guard && no_worse(measures(out), input)) {
      chosen = save();
      chosen_round = rounds;
    }
  }
  if (settings.guard && chosen_round < rounds) {
    restore(chosen);
    report.guarded = static_cast<std::size_t>(rounds - chosen_round);
  }
  const auto after = objective.terms(z);
  report.corners_after = after.corners;
  report.columns_after = after.columns;
}

// The descent, then the lift, from `grids`; with the guard the input's measures pick the round and
// undo a lift that leaves one worse, and with `bounded` the quantile bounds steer both.
GridStack optimize(const GridStack& grids, const OrthogonalitySettings& settings, const Measures& input, bool bounded,
                   OrthogonalityReport& report) {
  GridStack out = grids;
  std::vector<std::unique_ptr<smoothing::HorizonPlan>> plans(out.horizons.size());
  descend(out, settings, input, bounded, plans, report);
  if (!settings.lift) return out;
  std::vector<std::vector<std::uint8_t>> movable;
  for (const HorizonGrid& g : out.horizons) movable.push_back(movable_nodes(out, g, settings));
  LiftBounds bounds;
  if (bounded) {
    // What the descent gained on the input, less one element of each quantile's count (what it
    // bettered stays better) and a margin of the means' for rounding, the lift may spend.
    const Measures now = measures(out, &input);
    bounds = {input.orthogonality_p5,
              input.tilt_p95,
              std::max<std::int64_t>(0, input.below - now.below - 1),
              std::max<std::int64_t>(0, input.past - now.past - 1),
              0.999 * (now.orthogonality_mean - input.orthogonality_mean) * static_cast<double>(now.quads),
              0.999 * (input.tilt_mean - now.tilt_mean) * static_cast<double>(now.edges)};
  }
  lift_worst_quads(out, movable, kHeldMargin, plans, report.lift, bounds);
  if (settings.guard && !no_worse(measures(out), input)) {  // it tilted columns, or bent other quads
    for (auto m = report.lift.moved.rbegin(); m != report.lift.moved.rend(); ++m) {
      out.horizons[m->horizon].xyz[m->node] = m->xyz;
      out.horizons[m->horizon].uv[m->node] = m->uv;
    }
    report.lift.undone = true;
  }
  return out;
}

// How many of the five measures are strictly better than the input's.
int bettered(const Measures& m, const Measures& input) {
  return (m.orthogonality_min > input.orthogonality_min) + (m.orthogonality_p5 > input.orthogonality_p5) +
         (m.orthogonality_mean > input.orthogonality_mean) + (m.tilt_mean < input.tilt_mean) +
         (m.tilt_p95 < input.tilt_p95);
}

}  // namespace

GridStack optimize_orthogonality(const GridStack& grids, const OrthogonalitySettings& settings,
                                 OrthogonalityReport& report) {
  if (!settings.guard) return optimize(grids, settings, Measures{}, false, report);
  // The plain descent gains most where it trades nothing; where it would trade, the bounded one
  // (whose bounds also hold back what it gains) is kept if it betters more of the measures.
  const Measures input = measures(grids);
  GridStack out = optimize(grids, settings, input, false, report);
  const int plain = bettered(measures(out), input);
  if (plain == 5) return out;
  OrthogonalityReport bounded_report;
  bounded_report.bounded = true;
  GridStack bounded = optimize(grids, settings, input, true, bounded_report);
  if (bettered(measures(bounded), input) <= plain) return out;
  report = std::move(bounded_report);
  return bounded;
}

}  // namespace basinmesh::optimization
