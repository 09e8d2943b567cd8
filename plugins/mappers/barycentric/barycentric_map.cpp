#include "barycentric_map.hpp"

#include "triangle_locator.hpp"

#include <basinmesh/parallel.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace basinmesh::mapping {
namespace {

constexpr std::array<std::array<int, 2>, 8> kDirection{
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

// A node's sectors step into a side only by a hair: far below any triangle, far above rounding.
constexpr double kNudge = 1e-7;

}  // namespace

namespace {

// A copy of a split node: where it steps into its side of the faults.
struct SideStep {
  std::size_t node;
  std::uint8_t copy;
  Vec2 step;
};

// Slack, in barycentric coordinates, for a point just outside its triangle: a grid node on the
// border may stand off the unfolded border by the chord error of the grid's own border (nodes
// re-spaced along it between its samples, where the border is not straight: modelA2's north side
// bends by 6 mm in plan, which unfolders.projection keeps). It is projected onto the border.
constexpr double kInside = 1e-6;
constexpr double kOnBorder = 1e-3;

// The position on side `step` of point p (on or next to a fault path), or nothing outside the horizon.
std::optional<std::pair<Vec3, std::int32_t>> on_side(const UnfoldedHorizon& h, const TriangleLocator& locator,
                                                     const Vec2& p, const Vec2& step, double slack = kInside) {
  const auto where = locator.locate({p[0] + step[0], p[1] + step[1]}, slack);
  if (!where) return std::nullopt;
  return std::pair{locator.position(where->triangle, p), h.triangle_block[where->triangle]};
}

double distance_to_line(const Vec3& p, const Vec3& c, const Vec3& d) {
  const Vec3 v{p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  const double t = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
  return std::hypot(v[0] - t * d[0], v[1] - t * d[1], v[2] - t * d[2]);
}

// The line that best fits points (their mean and principal direction, by power iteration).
std::pair<Vec3, Vec3> fit_line(const std::vector<Vec3>& points) {
  Vec3 c{0, 0, 0};
  for (const auto& p : points)
    for (int k = 0; k < 3; ++k) c[k] += p[k] / static_cast<double>(points.size());
  std::array<std::array<double, 3>, 3> m{};
  for (const auto& p : points)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m[a][b] += (p[a] - c[a]) * (p[b] - c[b]);
  Vec3 d{0, 0, 1};  // pillars are steep: start from the vertical
  for (int it = 0; it < 64; ++it) {
    Vec3 e{0, 0, 0};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) e[a] += m[a][b] * d[b];
    const double n = std::hypot(e[0], e[1], e[2]);
    if (!(n > 0)) break;
    for (int a = 0; a < 3; ++a) d[a] = e[a] / n;
  }
  return {c, d};
}

// Arc length of a polyline at each vertex.
std::vector<double> arc(const std::vector<Vec2>& p) {
  std::vector<double> s(p.size(), 0.0);
  for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + std::hypot(p[k][0] - p[k - 1][0], p[k][1] - p[k - 1][1]);
  return s;
}

Vec2 at_arc(const std::vector<Vec2>& p, const std::vector<double>& s, double t) {
  const auto it = std::upper_bound(s.begin(), s.end(), t);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - s.begin()), 1, p.size() - 1);
  const double span = s[k] - s[k - 1];
  const double f = span > 0 ? std::clamp((t - s[k - 1]) / span, 0.0, 1.0) : 0.0;
  return {p[k - 1][0] + f * (p[k][0] - p[k - 1][0]), p[k - 1][1] + f * (p[k][1] - p[k - 1][1])};
}

double arc_of(const std::vector<Vec2>& p, const std::vector<double>& s, const Vec2& q) {
  double best = std::numeric_limits<double>::max(), at = 0;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const Vec2 d{p[k + 1][0] - p[k][0], p[k + 1][1] - p[k][1]};
    const double len2 = d[0] * d[0] + d[1] * d[1];
    const double t = len2 > 0 ? std::clamp(((q[0] - p[k][0]) * d[0] + (q[1] - p[k][1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
    const double e = std::hypot(q[0] - p[k][0] - t * d[0], q[1] - p[k][1] - t * d[1]);
    if (e < best) {
      best = e;
      at = s[k] + t * (s[k + 1] - s[k]);
    }
  }
  return at;
}

// The path of fault f nearest q (a fault cut where it crosses another has two on a horizon), or null.
const FaultPath* nearest_path(const UnfoldedHorizon& uh, std::int16_t f, const Vec2& q) {
  const FaultPath* best = nullptr;
  double nearest = std::numeric_limits<double>::max();
  for (const auto& fp : uh.fault_paths) {
    if (fp.fault != f) continue;
    const auto& p = fp.path.points;
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      const Vec2 d{p[k + 1][0] - p[k][0], p[k + 1][1] - p[k][1]};
      const double len2 = d[0] * d[0] + d[1] * d[1];
      const double t =
          len2 > 0 ? std::clamp(((q[0] - p[k][0]) * d[0] + (q[1] - p[k][1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
      if (const double e = std::hypot(q[0] - p[k][0] - t * d[0], q[1] - p[k][1] - t * d[1]); e < nearest) {
        nearest = e;
        best = &fp;
      }
    }
  }
  return best;
}

// A node with one copy matched onto a fault's trace all the same (beside a tip, where the wall stops short
// of it; nodes not on a fault path are left alone, so the common case costs nothing): the triangles on its two sides
// give two points, the throw apart. Which one a point location returns is up to rounding, so that two horizons alike
// could take different sides; the node takes their mean instead, the same on every horizon. Elsewhere `at`, the located
// point, is returned as it is.
Vec3 across_a_lip(const TriangleLocator& locator, const Vec2& p, const Vec3& at, const GridStack& grids,
                  const HorizonGrid& g, std::uint32_t i, std::uint32_t j) {
  if (!(g.flags[grids.node(i, j)] & kFaultPath)) return at;
  const std::uint32_t ni = i + 1 < grids.ni ? i + 1 : i - 1;  // a neighbour: the scale of a step
  const Vec2& q = g.uv[grids.node(ni, j)];
  const double step = kNudge * std::hypot(q[0] - p[0], q[1] - p[1]);
  std::vector<Vec3> sides{at};
  for (const auto& [dx, dy] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
    const auto where = locator.locate({p[0] + dx * step, p[1] + dy * step});
    if (!where) continue;
    const Vec3 other = locator.position(where->triangle, p);
    // The same point up to rounding (of coordinates as large as a UTM grid's), or the other side.
    const double rounding = 1e-6 + 1e-12 * std::hypot(at[0], at[1], at[2]);
    const bool seen = std::any_of(sides.begin(), sides.end(), [&](const Vec3& s) {
      return std::hypot(s[0] - other[0], s[1] - other[1], s[2] - other[2]) <= rounding;
    });
    if (!seen) sides.push_back(other);
  }
  if (sides.size() == 1) return at;
  Vec3 mean{0, 0, 0};
  for (const auto& s : sides)
    for (int d = 0; d < 3; ++d) mean[d] += s[d] / static_cast<double>(sides.size());
  return mean;
}

// The fault whose walls touch node n; -1 when none does, -2 where walls of two faults meet (a junction).
std::int16_t fault_at(const GridStack& grids, const HorizonGrid& g, std::size_t n) {
  const std::uint32_t i = static_cast<std::uint32_t>(n % grids.ni), j = static_cast<std::uint32_t>(n / grids.ni);
  auto edge = [&](std::uint32_t ii, std::uint32_t jj, GridEdge e) { return g.edge_fault[grids.node(ii, jj)][e]; };
  std::int16_t found = -1;
  for (const std::int16_t f :
       {edge(i, j, kEast), edge(i, j, kNorth), edge(i, j, kDiagonal), i > 0 ? edge(i - 1, j, kEast) : std::int16_t{-1},
        j > 0 ? edge(i, j - 1, kNorth) : std::int16_t{-1},
        i > 0 && j > 0 ? edge(i - 1, j - 1, kDiagonal) : std::int16_t{-1},
        i > 0 ? edge(i - 1, j, kAntiDiagonal) : std::int16_t{-1},
        j > 0 ? edge(i, j - 1, kAntiDiagonal) : std::int16_t{-1}})
    if (f >= 0) {
      if (found >= 0 && f != found) return -2;
      found = f;
    }
  return found;
}

// Every copy of a split node, on every horizon, slid along its own lip onto one line, the
// node's pillar, fitted through them all. The two sides' lips then cross the pillar at the
// same place, so the other side's lips meet a cell's fault edge on the edge (exactly on a
// planar fault), not beside it. Copies on the border stay: they lie on the fault's line on
// the box side already.
void align_pillars(GridStack& out, const std::vector<std::unique_ptr<TriangleLocator>>& locators,
                   const std::vector<std::vector<SideStep>>& steps, int threads, MapReport& report) {
  const auto& unfolded = *out.unfolded;
  std::map<std::size_t, std::vector<std::pair<std::size_t, std::size_t>>> by_node;  // node -> (horizon, step)
  for (std::size_t h = 0; h < steps.size(); ++h)
    for (std::size_t k = 0; k < steps[h].size(); ++k) by_node[steps[h][k].node].emplace_back(h, k);
  // Each node's copies alone, nodes side by side; the counts summed in node order.
  const std::vector<std::pair<std::size_t, std::vector<std::pair<std::size_t, std::size_t>>>> nodes(by_node.begin(),
                                                                                                    by_node.end());
  std::vector<MapReport> slid(nodes.size());
  parallel_for(nodes.size(), threads, [&](std::size_t at) {
    const auto& [n, list] = nodes[at];
    MapReport& counts = slid[at];
    std::vector<Vec3> points;
    for (const auto& [h, k] : list) points.push_back(copy_xyz(out.horizons[h], n, steps[h][k].copy));
    const auto line = fit_line(points);  // (centre, direction); named: lambdas below use them
    const Vec3& centre = line.first;
    const Vec3& direction = line.second;
    for (const auto& entry : list) {
      const std::size_t h = entry.first, k = entry.second;
      HorizonGrid& g = out.horizons[h];
      if (g.flags[n] & kBorder) continue;
      const std::int16_t f = fault_at(out, g, n);
      if (f == -2) continue;  // a junction's copies each lie on their own side of two faults already
      const UnfoldedHorizon& uh = unfolded.horizons[h];
      const FaultPath* path = nearest_path(uh, f, g.uv[n]);
      if (!path) continue;
      const auto& p = path->path.points;
      const auto s = arc(p);
      const SideStep& step = steps[h][k];
      const std::uint32_t i = static_cast<std::uint32_t>(n % out.ni), j = static_cast<std::uint32_t>(n / out.ni);
      const Vec2& neighbour = g.uv[out.node(i > 0 ? i - 1 : i + 1, j)];
      const double window = std::hypot(g.uv[n][0] - neighbour[0], g.uv[n][1] - neighbour[1]);
      const double s0 = arc_of(p, s, g.uv[n]);
      auto miss = [&](double t) {
        const auto x = on_side(uh, *locators[h], at_arc(p, s, t), step.step);
        return x ? distance_to_line(x->first, centre, direction) : std::numeric_limits<double>::max();
      };
      // Sample the lip a cell either way, then narrow the best bracket by golden sections.
      const double lo = std::max(0.0, s0 - window), hi = std::min(s.back(), s0 + window);
      constexpr int kSamples = 40;
      double best_t = s0, best = miss(s0);
      for (int q = 0; q <= kSamples; ++q)
        if (const double t = lo + (hi - lo) * q / kSamples, e = miss(t); e < best) {
          best = e;
          best_t = t;
        }
      double a = std::max(lo, best_t - (hi - lo) / kSamples), b = std::min(hi, best_t + (hi - lo) / kSamples);
      constexpr double kGolden = 0.6180339887498949;
      for (int it = 0; it < 40; ++it) {
        const double x1 = b - kGolden * (b - a), x2 = a + kGolden * (b - a);
        if (miss(x1) < miss(x2))
          b = x2;
        else
          a = x1;
      }
      const double t = 0.5 * (a + b);
      const auto x = on_side(uh, *locators[h], at_arc(p, s, t), step.step);
      if (!x || miss(t) > best) continue;
      Vec3& target = step.copy == 0 ? g.xyz[n] : const_cast<Vec3&>(copy_xyz(g, n, step.copy));
      counts.largest_slide = std::max(
          counts.largest_slide, std::hypot(x->first[0] - target[0], x->first[1] - target[1], x->first[2] - target[2]));
      target = x->first;
      ++counts.aligned;
    }
  });
  for (const MapReport& r : slid) {
    report.aligned += r.aligned;
    report.largest_slide = std::max(report.largest_slide, r.largest_slide);
  }
}

}  // namespace

GridStack map_to_3d(const GridStack& grids, const MapSettings& settings, MapReport& report) {
  GridStack out = grids;
  const std::size_t nh = out.horizons.size();
  std::vector<std::unique_ptr<TriangleLocator>> locators(nh);
  std::vector<std::vector<SideStep>> steps(nh);
  std::vector<MapReport> mapped(nh);  // each horizon's counts, summed in order
  parallel_for(nh, settings.threads, [&](std::size_t hi) {
    HorizonGrid& g = out.horizons[hi];
    const UnfoldedHorizon& h = grids.unfolded->horizons[hi];
    locators[hi] = std::make_unique<TriangleLocator>(h);
    const TriangleLocator& locator = *locators[hi];
    MapReport& counts = mapped[hi];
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
          Vec2 step{0, 0};
          if (copies > 1) {  // step into a sector of this copy's side
            for (int s = 0; s < 8; ++s) {
              const int i1 = static_cast<int>(i) + kDirection[s][0], j1 = static_cast<int>(j) + kDirection[s][1];
              const int i2 = static_cast<int>(i) + kDirection[(s + 1) % 8][0];
              const int j2 = static_cast<int>(j) + kDirection[(s + 1) % 8][1];
              const bool inside = i1 >= 0 && j1 >= 0 && i2 >= 0 && j2 >= 0 && i1 < static_cast<int>(out.ni) &&
                                  i2 < static_cast<int>(out.ni) && j1 < static_cast<int>(out.nj) &&
                                  j2 < static_cast<int>(out.nj);
              if (inside && node_copy(out, g, i, j, s) == c) {
                const Vec2& a = g.uv[out.node(static_cast<std::uint32_t>(i1), static_cast<std::uint32_t>(j1))];
                const Vec2& b = g.uv[out.node(static_cast<std::uint32_t>(i2), static_cast<std::uint32_t>(j2))];
                step = {kNudge * (0.5 * (a[0] + b[0]) - p[0]), kNudge * (0.5 * (a[1] + b[1]) - p[1])};
                break;
              }
            }
            steps[hi].push_back({n, c, step});
          }
          const auto x = on_side(h, locator, p, step, (g.flags[n] & kBorder) ? kOnBorder : kInside);
          if (!x) {
            char buffer[160];
            std::snprintf(buffer, sizeof buffer,
                          ": grid node (%u,%u) at uv (%.9g, %.9g) lies outside the unfolded horizon", i, j, p[0], p[1]);
            throw std::invalid_argument("horizon " + name + buffer);
          }
          if (c == 0) {
            g.xyz[n] = copies == 1 ? across_a_lip(locator, p, x->first, out, g, i, j) : x->first;
            g.block[n] = x->second;
          } else {
            g.splits.push_back({static_cast<std::uint32_t>(n), c, x->first, x->second});
            ++counts.split;
          }
        }
        ++counts.nodes;
      }
  });
  for (const MapReport& counts : mapped) {
    report.split += counts.split;
    report.nodes += counts.nodes;
  }
  // Walls that move between horizons (placement per_horizon) are meshed in fault bands, which
  // keep every copy on its own lip: no pillars to slide onto.
  if (settings.align_pillars && !fault_walls_move(out)) align_pillars(out, locators, steps, settings.threads, report);
  return out;
}

}  // namespace basinmesh::mapping
