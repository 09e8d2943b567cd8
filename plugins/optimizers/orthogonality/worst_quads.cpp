#include "worst_quads.hpp"

#include "orthogonality_objective.hpp"
#include "quad_pieces.hpp"

#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/data/grid_quality.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

namespace basinmesh::optimization {
namespace {

constexpr int kSweeps = 4;      // passes over the quads near the worst, while one moves a node
constexpr int kLevels = 6;      // step halvings of the compass search, from a quarter of an edge
constexpr int kSteps = 8;       // steps per level
constexpr double kRise = 1e-9;  // the least rise of the score that counts
constexpr double kMeanWeight = 3;

// The whole quads with corner (i,j): their worst orthogonality and their mean.
struct Around {
  double worst = 2, mean = 1, sum = 0;
  int below = 0;  // quads under the bounds' orthogonality floor
  // Lifted: the worst no lower and the score higher. The mean is in the score so that a move
  // trades little of the neighbours' quality for the worst's (max-min alone took modelA2's P5 from
  // 0.9966 to 0.9954 and its mean from 0.9874 to 0.9869; with 3 x the mean, 0.9962 and 0.9875).
  [[nodiscard]] double score() const { return worst + kMeanWeight * mean; }
  [[nodiscard]] bool better_than(const Around& o) const { return worst >= o.worst && score() > o.score() + kRise; }
};

// Around (i,j), or nothing when a quad or a triangle of a quad a fault cuts along its diagonal,
// with that corner, is folded in plan.
std::optional<Around> around(const GridStack& grids, const HorizonGrid& g, std::uint32_t i, std::uint32_t j,
                             double floor) {
  Around out;
  double sum = 0;
  int n = 0;
  for (std::uint32_t qj = j ? j - 1 : 0; qj <= j && qj + 1 < grids.nj; ++qj)
    for (std::uint32_t qi = i ? i - 1 : 0; qi <= i && qi + 1 < grids.ni; ++qi) {
      const auto& walls = g.edge_fault[grids.node(qi, qj)];
      if (walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0) {
        for (const auto& piece : walls[kDiagonal] >= 0 ? kDiagonalPieces : kAntiDiagonalPieces) {
          std::array<Vec3, 3> p{};
          bool has = false;
          for (int k = 0; k < 3; ++k) {
            const std::uint32_t ci = qi + piece[k].di, cj = qj + piece[k].dj;
            has = has || (ci == i && cj == j);
            p[k] = copy_xyz(g, grids.node(ci, cj), node_copy(grids, g, ci, cj, piece[k].sector));
          }
          if (has && !(plan_turn(p[0], p[1], p[2]) > 0)) return std::nullopt;
        }
        continue;
      }
      const auto p = quad_corners(grids, g, qi, qj);
      for (int k = 0; k < 4; ++k)
        if (!(plan_turn(p[k], p[(k + 1) % 4], p[(k + 3) % 4]) > 0)) return std::nullopt;
      const double q = quad_orthogonality(p);
      out.below += q < floor;
      out.worst = std::min(out.worst, q);
      sum += q;
      ++n;
    }
  if (n) out.mean = sum / n;
  out.sum = sum;
  return out;
}

// The scaled Jacobians of the column cells above and below the quads with corner (i,j) of
// horizon h, in a fixed order (which cells exist does not depend on where the node is).
std::vector<double> cells_around(const GridStack& grids, std::size_t h, std::uint32_t i, std::uint32_t j) {
  std::vector<double> out;
  for (const std::size_t upper : {h - 1, h}) {
    if (upper >= grids.horizons.size() || upper + 1 >= grids.horizons.size()) continue;  // h - 1 wraps for h = 0
    for (std::uint32_t qj = j ? j - 1 : 0; qj <= j && qj + 1 < grids.nj; ++qj)
      for (std::uint32_t qi = i ? i - 1 : 0; qi <= i && qi + 1 < grids.ni; ++qi)
        if (const auto cell = column_cell(grids, upper, qi, qj))
          out.push_back(scaled_jacobian(CellType::hexahedron, *cell));
  }
  return out;
}

// Node (i,j)'s column edges up and down, as grid_quality measures them: how many tilt more than
// `ceiling` degrees, and the sum of their tilts in degrees.
struct Tilts {
  int past = 0;
  double sum = 0;
};
Tilts column_tilts(const GridStack& grids, std::size_t h, std::uint32_t i, std::uint32_t j, double ceiling) {
  Tilts out;
  for (const std::size_t other : {h - 1, h + 1}) {
    if (other >= grids.horizons.size()) continue;  // h - 1 wraps for h = 0
    const auto [a, b] = column_edge(grids, grids.horizons[h], grids.horizons[other], i, j);
    const double tilt = tilt_degrees(a, b);
    out.past += tilt > ceiling;
    out.sum += tilt;
  }
  return out;
}

double stack_worst(const GridStack& grids) {
  double worst = 1;
  for (const HorizonGrid& g : grids.horizons) {
    const auto quality = whole_quad_orthogonality(grids, g);
    worst = std::min(worst, *std::min_element(quality.begin(), quality.end()));
  }
  return worst;
}

// Node (i,j) of horizon h moved by compass search to where the quads around it are best (Around);
// returns the steps taken.
std::size_t lift_node(GridStack& grids, std::size_t h, std::uint32_t i, std::uint32_t j,
                      const smoothing::HorizonPlan& plan, LiftBounds& bounds) {
  HorizonGrid& g = grids.horizons[h];
  const std::size_t v = grids.node(i, j);
  const auto start = around(grids, g, i, j, bounds.orthogonality_floor);
  if (!start) return 0;  // folded already: the assembler's checks say so
  Around best = *start;
  std::vector<double> floors = cells_around(grids, h, i, j);
  for (double& f : floors)  // a cell the assembler does not build as a hexahedron has no floor
    f = f > 0 ? std::min(OrthogonalityObjective::kCellFloor, f - 1e-12) : -std::numeric_limits<double>::infinity();
  const Tilts tilts = column_tilts(grids, h, i, j, bounds.tilt_ceiling);
  auto kept = [&](const Around& now) {  // the cells' floors and the bounds
    const auto cells = cells_around(grids, h, i, j);
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (!(cells[k] >= floors[k])) return false;
    const Tilts t = column_tilts(grids, h, i, j, bounds.tilt_ceiling);
    return now.below - start->below <= bounds.below_slack && t.past - tilts.past <= bounds.past_slack &&
           start->sum - now.sum <= bounds.orthogonality_slack && t.sum - tilts.sum <= bounds.tilt_slack;
  };
  double length = 0;
  int edges = 0;
  for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
    const auto ii = static_cast<std::int64_t>(i) + di, jj = static_cast<std::int64_t>(j) + dj;
    if (ii < 0 || jj < 0 || ii >= grids.ni || jj >= grids.nj) continue;
    const Vec3& w = g.xyz[grids.node(static_cast<std::uint32_t>(ii), static_cast<std::uint32_t>(jj))];
    length += std::hypot(w[0] - g.xyz[v][0], w[1] - g.xyz[v][1]);
    ++edges;
  }
  if (edges == 0) return 0;
  constexpr double r = 0.7071067811865476;
  constexpr std::array<std::array<double, 2>, 8> kCompass{
      {{1, 0}, {r, r}, {0, 1}, {-r, r}, {-1, 0}, {-r, -r}, {0, -1}, {r, -r}}};
  std::size_t steps = 0;
  double s = 0.25 * length / edges;
  for (int level = 0; level < kLevels; ++level, s /= 2)
    for (int step = 0; step < kSteps; ++step) {
      const Vec3 at = g.xyz[v];
      const Vec2 at_uv = g.uv[v];
      std::optional<smoothing::Landing> chosen;
      Around chosen_around = best;
      for (const auto& d : kCompass) {
        const auto landing = plan.land(g.block[v], {at[0] + s * d[0], at[1] + s * d[1]});
        if (!landing) continue;
        g.xyz[v] = landing->xyz;
        g.uv[v] = landing->uv;
        if (const auto a = around(grids, g, i, j, bounds.orthogonality_floor);
            a && a->better_than(chosen_around) && kept(*a)) {
          chosen_around = *a;
          chosen = landing;
        }
        g.xyz[v] = at;
        g.uv[v] = at_uv;
      }
      if (!chosen) break;
      g.xyz[v] = chosen->xyz;
      g.uv[v] = chosen->uv;
      best = chosen_around;
      ++steps;
    }
  const Tilts now = column_tilts(grids, h, i, j, bounds.tilt_ceiling);
  bounds.below_slack -= best.below - start->below;
  bounds.past_slack -= now.past - tilts.past;
  bounds.orthogonality_slack -= start->sum - best.sum;
  bounds.tilt_slack -= now.sum - tilts.sum;
  return steps;
}

}  // namespace

std::vector<double> whole_quad_orthogonality(const GridStack& grids, const HorizonGrid& g) {
  std::vector<double> quality(grids.nodes_per_horizon(), 2.0);
  for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
    for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
      const auto& walls = g.edge_fault[grids.node(i, j)];
      if (walls[kDiagonal] < 0 && walls[kAntiDiagonal] < 0)
        quality[grids.node(i, j)] = quad_orthogonality(quad_corners(grids, g, i, j));
    }
  return quality;
}

void lift_worst_quads(GridStack& grids, const std::vector<std::vector<std::uint8_t>>& movable, double margin,
                      std::vector<std::unique_ptr<smoothing::HorizonPlan>>& plans, LiftReport& report,
                      LiftBounds bounds) {
  report.worst_before = report.worst_after = stack_worst(grids);
  const double below = report.worst_before + margin * (1 - report.worst_before);
  for (int sweep = 0; sweep < kSweeps; ++sweep) {
    const std::size_t moves = report.moves;
    std::vector<std::tuple<double, std::size_t, std::size_t>> low;  // (orthogonality, horizon, quad), worst first
    for (std::size_t h = 0; h < grids.horizons.size(); ++h) {
      const auto quality = whole_quad_orthogonality(grids, grids.horizons[h]);
      for (std::size_t q = 0; q < quality.size(); ++q)
        if (quality[q] < below) low.emplace_back(quality[q], h, q);
    }
    std::sort(low.begin(), low.end());
    if (sweep == 0) report.quads += low.size();
    for (const auto& [q, h, quad] : low) {
      if (!plans[h]) plans[h] = std::make_unique<smoothing::HorizonPlan>(grids.unfolded->horizons[h]);
      const auto qi = static_cast<std::uint32_t>(quad % grids.ni), qj = static_cast<std::uint32_t>(quad / grids.ni);
      for (const CornerAt& c : kWhole) {
        const std::size_t v = grids.node(qi + c.di, qj + c.dj);
        if (!movable[h][v]) continue;
        const MovedNode was{h, v, grids.horizons[h].xyz[v], grids.horizons[h].uv[v]};
        const std::size_t steps = lift_node(grids, h, qi + c.di, qj + c.dj, *plans[h], bounds);
        report.moves += steps;
        if (steps) report.moved.push_back(was);
      }
    }
    if (report.moves == moves) break;
  }
  report.worst_after = stack_worst(grids);
}

}  // namespace basinmesh::optimization
