#include "matched_nodes.hpp"

#include "edge_bins.hpp"
#include "grid_refinement.hpp"
#include "match_order.hpp"

#include <basinmesh/data/plane.hpp>
#include <basinmesh/parallel.hpp>

#include <stencil_matrix.hpp>
#include <structured_multigrid.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

namespace basinmesh::matching {
namespace {

using plane::cross;
// The grid-follow solve's relative residual: its nodes are within 1e-8 of a cell of a direct solve's.
constexpr double kFollowTolerance = 1e-10;
constexpr auto dist = plane::distance;

struct Crossing {
  double s;  // position along the path: segment index + fraction
  std::size_t a, b;
  Vec2 point;
};

// Where segment pq crosses segment ab (parameters along pq and ab), if it does.
bool intersect(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b, double& tp, double& ta) {
  const Vec2 r{q[0] - p[0], q[1] - p[1]};
  const Vec2 s{b[0] - a[0], b[1] - a[1]};
  const double den = r[0] * s[1] - r[1] * s[0];
  if (den == 0) return false;
  const Vec2 w{a[0] - p[0], a[1] - p[1]};
  tp = (w[0] * s[1] - w[1] * s[0]) / den;
  ta = (w[0] * r[1] - w[1] * r[0]) / den;
  return tp >= 0 && tp < 1 && ta >= 0 && ta <= 1;
}

// Where a fault would match better with more grid nodes: a junction no node could reach.
struct Refinement {
  std::size_t horizon;
  Vec2 at;
};

class HorizonMatcher {
 public:
  HorizonMatcher(const GridStack& grids, HorizonGrid& grid, const MatchSettings& settings, MatchReport& report,
                 std::size_t horizon, std::string where, std::optional<Refinement>* wish = nullptr)
      : grids_(grids), g_(grid), report_(report), horizon_(horizon), where_(std::move(where)), wish_(wish) {
    const double rad = settings.max_angle * std::numbers::pi / 180.0;
    cos_max_ = std::cos(rad);
  }

  // The chain of nodes the path's crossings move, in path order. A path that ends on another
  // fault's ends at the node of that fault's chain (ends_on, matched before) next to its last
  // node and nearest the junction, moved onto the junction (along the other fault's path, which
  // the junction lies on) unless a quad around it would fold: its copies then fall in the blocks
  // the two faults separate there.
  std::vector<std::size_t> match(const Polyline2& path, bool starts_inside, bool ends_inside,
                                 const std::vector<std::size_t>* ends_on = nullptr,
                                 const std::vector<std::size_t>* starts_on = nullptr) {
    const auto& p = path.points;
    std::vector<Crossing> crossings;
    const std::uint32_t ni = grids_.ni;
    const EdgeBins edges(grids_, g_.uv, p);
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      const double x0 = std::min(p[k][0], p[k + 1][0]), x1 = std::max(p[k][0], p[k + 1][0]);
      const double y0 = std::min(p[k][1], p[k + 1][1]), y1 = std::max(p[k][1], p[k + 1][1]);
      for (const std::uint64_t key : edges.near(x0, y0, x1, y1)) {  // in the grid's order: ties sort alike
        const auto a = static_cast<std::size_t>(key / 2);
        const std::size_t b = key % 2 == 0 ? a + 1 : a + ni;
        const Vec2& ua = g_.uv[a];
        const Vec2& ub = g_.uv[b];
        if (std::max(ua[0], ub[0]) < x0 || std::min(ua[0], ub[0]) > x1 || std::max(ua[1], ub[1]) < y0 ||
            std::min(ua[1], ub[1]) > y1)
          continue;
        double tp = 0, ta = 0;
        if (intersect(p[k], p[k + 1], ua, ub, tp, ta))
          crossings.push_back({static_cast<double>(k) + tp,
                               a,
                               b,
                               {p[k][0] + tp * (p[k + 1][0] - p[k][0]), p[k][1] + tp * (p[k + 1][1] - p[k][1])}});
      }
    }
    std::stable_sort(crossings.begin(), crossings.end(),
                     [](const Crossing& a, const Crossing& b) { return a.s < b.s; });
    std::vector<std::size_t> chain;
    auto append = [&](std::size_t n) {
      if (chain.empty() || chain.back() != n) chain.push_back(n);
    };
    if (!starts_inside && !starts_on)
      if (const auto n = onto_border(p.front())) append(*n);
    for (const auto& c : crossings) {
      const bool a_first = dist(g_.uv[c.a], c.point) <= dist(g_.uv[c.b], c.point);
      const std::size_t first = a_first ? c.a : c.b;
      const std::size_t second = a_first ? c.b : c.a;
      if (!chain.empty() && chain.back() == first)
        continue;  // the node the path just moved is the nearer end: the crossing is matched by it. Moving
                   // the other end instead would put two chain nodes a few metres apart: a collapsed quad.
      if (try_move(first, c.point, border_edge(c.a, c.b)))
        append(first);
      else if (try_move(second, c.point, border_edge(c.a, c.b)))
        append(second);
      else if (!((g_.flags[c.a] & kFaultPath) && (g_.flags[c.b] & kFaultPath)))
        ++report_.refused;  // (an edge whose ends are both on the path already is matched)
    }
    if (ends_on) {
      end_on_junction(chain, *ends_on, p.back());
    } else if (!ends_inside) {
      if (const auto n = onto_border(p.back())) append(*n);
    } else {
      take_tip(chain, false, p.back());
    }
    if (starts_inside) take_tip(chain, true, p.front());
    if (starts_on && !chain.empty()) {  // the first point meets another fault too: its junction, as the last's
      std::reverse(chain.begin(), chain.end());
      end_on_junction(chain, *starts_on, p.front());
      std::reverse(chain.begin(), chain.end());
    }
    return chain;
  }

  // A tip inside the horizon: the free neighbour of the chain's end (its front or back) nearest the tip
  // moves onto it, if it is nearer the tip than that end and no quad folds.
  void take_tip(std::vector<std::size_t>& chain, bool front, const Vec2& tip) {
    if (chain.empty()) return;
    const std::size_t end = front ? chain.front() : chain.back();
    std::size_t best = SIZE_MAX;
    double d = std::numeric_limits<double>::max();
    for (const std::size_t n : neighbours(end))
      if (!(g_.flags[n] & kFaultPath) && dist(g_.uv[n], tip) < d) {
        d = dist(g_.uv[n], tip);
        best = n;
      }
    if (best == SIZE_MAX || d >= dist(g_.uv[end], tip) || !try_move(best, tip, false)) return;
    if (front)
      chain.insert(chain.begin(), best);
    else
      chain.push_back(best);
  }

  // Puts a chain matched on another horizon onto this horizon's path, each
  // node at the same fraction of the path's length as on the reference.
  void place(const std::vector<std::size_t>& chain, const std::vector<double>& fraction, const Polyline2& path) {
    const auto& p = path.points;
    std::vector<double> s(p.size(), 0.0);
    for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + dist(p[k - 1], p[k]);
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const double target = fraction[k] * s.back();
      const auto it = std::lower_bound(s.begin(), s.end(), target);
      const std::size_t m = std::clamp<std::size_t>(static_cast<std::size_t>(it - s.begin()), 1, p.size() - 1);
      const double span = s[m] - s[m - 1];
      const double f = span > 0 ? std::clamp((target - s[m - 1]) / span, 0.0, 1.0) : 0.0;
      g_.uv[chain[k]] = {p[m - 1][0] + f * (p[m][0] - p[m - 1][0]), p[m - 1][1] + f * (p[m][1] - p[m - 1][1])};
      g_.flags[chain[k]] |= kFaultPath;
      ++report_.moved;
    }
  }

  // The fraction of the path's length at which each chain node lies.
  static std::vector<double> fractions(const std::vector<std::size_t>& chain, const HorizonGrid& g,
                                       const Polyline2& path) {
    const auto& p = path.points;
    std::vector<double> s(p.size(), 0.0);
    for (std::size_t k = 1; k < p.size(); ++k) s[k] = s[k - 1] + dist(p[k - 1], p[k]);
    std::vector<double> out;
    for (const std::size_t n : chain) {
      const Vec2& q = g.uv[n];
      double best = std::numeric_limits<double>::max(), at = 0;
      for (std::size_t k = 0; k + 1 < p.size(); ++k) {
        const Vec2 d{p[k + 1][0] - p[k][0], p[k + 1][1] - p[k][1]};
        const double len2 = d[0] * d[0] + d[1] * d[1];
        const double t =
            len2 > 0 ? std::clamp(((q[0] - p[k][0]) * d[0] + (q[1] - p[k][1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
        if (const double e = dist(q, {p[k][0] + t * d[0], p[k][1] + t * d[1]}); e < best) {
          best = e;
          at = s[k] + t * (s[k + 1] - s[k]);
        }
      }
      out.push_back(s.back() > 0 ? at / s.back() : 0.0);
    }
    return out;
  }

  void wall(const std::vector<std::size_t>& chain, std::int16_t fault, const std::string& fault_name) {
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const std::size_t a = std::min(chain[k], chain[k + 1]);
      const std::size_t b = std::max(chain[k], chain[k + 1]);
      const std::uint32_t ia = a % grids_.ni, ja = static_cast<std::uint32_t>(a / grids_.ni);
      const std::uint32_t ib = b % grids_.ni, jb = static_cast<std::uint32_t>(b / grids_.ni);
      if (jb == ja && ib == ia + 1)
        g_.edge_fault[a][kEast] = fault;
      else if (ib == ia && jb == ja + 1)
        g_.edge_fault[a][kNorth] = fault;
      else if (jb == ja + 1 && ib == ia + 1) {
        g_.edge_fault[a][kDiagonal] = fault;
        ++report_.diagonals;
      } else if (jb == ja + 1 && ib + 1 == ia) {
        g_.edge_fault[grids_.node(ib, ja)][kAntiDiagonal] = fault;
        ++report_.diagonals;
      } else {
        char buffer[200];
        std::snprintf(buffer, sizeof buffer,
                      ": fault %s leaves a gap between matched nodes (%u,%u) and (%u,%u) near uv (%.6g, %.6g): "
                      "a crossing could not move either end; refine the grid (cells) or raise max_angle",
                      fault_name.c_str(), ia, ja, ib, jb, g_.uv[a][0], g_.uv[a][1]);
        throw TooFewNodes(where_ + buffer, horizon_,
                          {(g_.uv[a][0] + g_.uv[b][0]) / 2, (g_.uv[a][1] + g_.uv[b][1]) / 2});
      }
    }
    report_.chain_nodes += chain.size();
  }

 private:
  [[nodiscard]] bool border_edge(std::size_t a, std::size_t b) const {
    return (g_.flags[a] & kBorder) && (g_.flags[b] & kBorder);
  }

  [[nodiscard]] std::vector<std::size_t> neighbours(std::size_t n) const {
    const auto i = static_cast<std::int64_t>(n % grids_.ni), j = static_cast<std::int64_t>(n / grids_.ni);
    std::vector<std::size_t> out;
    for (std::int64_t dj = -1; dj <= 1; ++dj)
      for (std::int64_t di = -1; di <= 1; ++di) {
        if ((di == 0 && dj == 0) || i + di < 0 || j + dj < 0 || i + di >= grids_.ni || j + dj >= grids_.nj) continue;
        out.push_back(grids_.node(static_cast<std::uint32_t>(i + di), static_cast<std::uint32_t>(j + dj)));
      }
    return out;
  }

  // Moves the nearer non-corner end of the border edge under p onto p.
  std::optional<std::size_t> onto_border(const Vec2& p) {
    std::size_t best_a = 0, best_b = 0;
    double best = std::numeric_limits<double>::max();
    const std::uint32_t ni = grids_.ni, nj = grids_.nj;
    auto consider = [&](std::size_t a, std::size_t b) {
      const Vec2& ua = g_.uv[a];
      const Vec2& ub = g_.uv[b];
      const Vec2 d{ub[0] - ua[0], ub[1] - ua[1]};
      const double len2 = d[0] * d[0] + d[1] * d[1];
      const double t = len2 > 0 ? std::clamp(((p[0] - ua[0]) * d[0] + (p[1] - ua[1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
      if (const double e = dist(p, {ua[0] + t * d[0], ua[1] + t * d[1]}); e < best) {
        best = e;
        best_a = a;
        best_b = b;
      }
    };
    for (std::uint32_t i = 0; i + 1 < ni; ++i) {
      consider(grids_.node(i, 0), grids_.node(i + 1, 0));
      consider(grids_.node(i, nj - 1), grids_.node(i + 1, nj - 1));
    }
    for (std::uint32_t j = 0; j + 1 < nj; ++j) {
      consider(grids_.node(0, j), grids_.node(0, j + 1));
      consider(grids_.node(ni - 1, j), grids_.node(ni - 1, j + 1));
    }
    const bool a_first = dist(g_.uv[best_a], p) <= dist(g_.uv[best_b], p);
    for (const std::size_t n : {a_first ? best_a : best_b, a_first ? best_b : best_a})
      if (try_move(n, p, true)) return n;
    ++report_.refused;
    return std::nullopt;
  }

  static Vec2 nearest_on(const Polyline2& path, const Vec2& q) {
    Vec2 best = path.points.front();
    double bd = std::numeric_limits<double>::max();
    for (std::size_t k = 0; k + 1 < path.points.size(); ++k) {
      const Vec2& a = path.points[k];
      const Vec2& b = path.points[k + 1];
      const Vec2 d{b[0] - a[0], b[1] - a[1]};
      const double len2 = d[0] * d[0] + d[1] * d[1];
      const double t = len2 > 0 ? std::clamp(((q[0] - a[0]) * d[0] + (q[1] - a[1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
      const Vec2 x{a[0] + t * d[0], a[1] + t * d[1]};
      if (const double e = dist(x, q); e < bd) {
        bd = e;
        best = x;
      }
    }
    return best;
  }

  // Moves node n to p if that keeps every quad around it convex with its angles inside the threshold.
  bool try_move(std::size_t n, const Vec2& p, bool along_border) {
    if (g_.flags[n] & (kCorner | kFaultPath)) return false;
    if ((g_.flags[n] & kBorder) && !along_border) return false;
    const Vec2 old = g_.uv[n];
    g_.uv[n] = p;
    if (!quads_valid(n)) {
      g_.uv[n] = old;
      return false;
    }
    g_.flags[n] |= kFaultPath;
    moved_from_[n] = old;
    ++report_.moved;
    return true;
  }

  // Ends the chain on the node of the other fault's chain next to its last node that can move onto
  // the junction (it stays on the other fault's path, which the junction lies on). Where none can,
  // because the chain's last node stands too close to the junction, that node goes back and the
  // one before it tries (twice at most). Without a junction node the chain is left as it is.
  void end_on_junction(std::vector<std::size_t>& chain, const std::vector<std::size_t>& other, const Vec2& junction) {
    auto candidates_at = [&](std::size_t end) {  // the other chain's nodes next to it, nearest the junction first
      std::vector<std::size_t> candidates;
      for (const std::size_t n : neighbours(end))
        if (std::find(other.begin(), other.end(), n) != other.end()) candidates.push_back(n);
      std::stable_sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
        return dist(g_.uv[a], junction) < dist(g_.uv[b], junction);
      });
      return candidates;
    };
    const std::vector<std::size_t> whole = chain;
    const std::vector<std::size_t> first = candidates_at(chain.back());
    std::vector<std::pair<std::size_t, Vec2>> undone;  // the nodes taken back, and where they were
    for (int attempt = 0; attempt < 3 && chain.size() > 1; ++attempt) {
      const std::vector<std::size_t> candidates = candidates_at(chain.back());
      for (const std::size_t n : candidates) {
        const Vec2 old = g_.uv[n];
        g_.uv[n] = junction;
        if (quads_valid(n)) {
          chain.push_back(n);
          return;
        }
        g_.uv[n] = old;
      }
      const std::size_t last = chain.back();
      const auto from = moved_from_.find(last);
      if (from == moved_from_.end()) break;
      undone.emplace_back(last, g_.uv[last]);
      g_.uv[last] = from->second;
      g_.flags[last] &= static_cast<std::uint8_t>(~kFaultPath);
      moved_from_.erase(from);
      --report_.moved;
      chain.pop_back();
    }
    // No node of the other chain can move onto the junction without folding a quad (modelA5 at
    // 60 x 60): the whole chain ends on the nearest one where it stands, on the other's path, and
    // the grid is refined there if it may be.
    if (first.empty()) return;
    if (wish_ && !*wish_) *wish_ = Refinement{horizon_, junction};
    for (auto it = undone.rbegin(); it != undone.rend(); ++it) {
      moved_from_[it->first] = g_.uv[it->first];
      g_.uv[it->first] = it->second;
      g_.flags[it->first] |= kFaultPath;
      ++report_.moved;
    }
    chain = whole;
    chain.push_back(first.front());
  }

  [[nodiscard]] bool quads_valid(std::size_t n) const {
    const auto i = static_cast<std::int64_t>(n % grids_.ni), j = static_cast<std::int64_t>(n / grids_.ni);
    for (std::int64_t qj = j - 1; qj <= j; ++qj)
      for (std::int64_t qi = i - 1; qi <= i; ++qi) {
        if (qi < 0 || qj < 0 || qi + 1 >= grids_.ni || qj + 1 >= grids_.nj) continue;
        const auto ui = static_cast<std::uint32_t>(qi), uj = static_cast<std::uint32_t>(qj);
        const std::array<const Vec2*, 4> c{&g_.uv[grids_.node(ui, uj)], &g_.uv[grids_.node(ui + 1, uj)],
                                           &g_.uv[grids_.node(ui + 1, uj + 1)], &g_.uv[grids_.node(ui, uj + 1)]};
        for (int k = 0; k < 4; ++k) {
          const Vec2& o = *c[k];
          const Vec2& a = *c[(k + 1) % 4];
          const Vec2& b = *c[(k + 3) % 4];
          if (!(cross(o, a, b) > 0)) return false;
          const double la = dist(o, a), lb = dist(o, b);
          const double cosine = ((a[0] - o[0]) * (b[0] - o[0]) + (a[1] - o[1]) * (b[1] - o[1])) / (la * lb);
          if (cosine < cos_max_ || cosine > -cos_max_) return false;  // past max_angle, or under 180 - max_angle
        }
      }
    return true;
  }

  const GridStack& grids_;
  HorizonGrid& g_;
  MatchReport& report_;
  std::size_t horizon_;
  std::string where_;
  std::optional<Refinement>* wish_;
  double cos_max_ = -1;
  std::map<std::size_t, Vec2> moved_from_;  // where the nodes this matcher moved stood
};

}  // namespace

namespace {

constexpr std::array<const char*, 4> kSides{"south", "east", "north", "west"};

// The box side a border node lies on (a corner counts as both: -1), or -1 inside.
int side_of(const GridStack& grids, std::size_t n) {
  const std::size_t i = n % grids.ni, j = n / grids.ni;
  const bool s = j == 0, e = i + 1 == grids.ni, nn = j + 1 == grids.nj, w = i == 0;
  if (s + e + nn + w != 1) return -1;
  return s ? 0 : e ? 1 : nn ? 2 : 3;
}

std::size_t nearest_border_node(const GridStack& grids, const HorizonGrid& g, const Vec2& p) {
  std::size_t best = 0;
  double d = std::numeric_limits<double>::max();
  for (std::size_t n = 0; n < grids.nodes_per_horizon(); ++n)
    if ((g.flags[n] & kBorder) && dist(g.uv[n], p) < d) {
      d = dist(g.uv[n], p);
      best = n;
    }
  return best;
}

// The point halfway along a path.
Vec2 middle_of(const Polyline2& path) {
  const auto& p = path.points;
  double total = 0;
  for (std::size_t k = 1; k < p.size(); ++k) total += dist(p[k - 1], p[k]);
  double s = 0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double l = dist(p[k - 1], p[k]);
    if (s + l >= total / 2 && l > 0) {
      const double f = (total / 2 - s) / l;
      return {p[k - 1][0] + f * (p[k][0] - p[k - 1][0]), p[k - 1][1] + f * (p[k][1] - p[k - 1][1])};
    }
    s += l;
  }
  return p.front();
}

// The path oriented like the reference path (same end first).
Polyline2 oriented_like(const Polyline2& path, const Polyline2& reference) {
  const auto& p = path.points;
  const auto& r = reference.points;
  if (dist(p.front(), r.back()) + dist(p.back(), r.front()) < dist(p.front(), r.front()) + dist(p.back(), r.back())) {
    Polyline2 out = path;
    std::reverse(out.points.begin(), out.points.end());
    return out;
  }
  return path;
}

// The grid follows its moved nodes: border nodes re-spaced between the fixed
// ones along each side, interior nodes by the discrete harmonic extension
// (5-point Laplacian) of the fixed nodes' displacement.
// The 5-point Laplacian of a grid's free nodes (neither border nor fault path) as a structured stencil:
// horizons whose fixed nodes are the same (every fault across every horizon, shared chains) share it.
smoothing::GridStencil follow_stencil(const GridStack& grids, const HorizonGrid& g) {
  const std::uint32_t ni = grids.ni, nj = grids.nj;
  auto fixed = [&](std::size_t v) { return (g.flags[v] & (kBorder | kFaultPath)) != 0; };
  smoothing::GridStencil a(ni, nj);
  for (std::uint32_t j = 1; j + 1 < nj; ++j)
    for (std::uint32_t i = 1; i + 1 < ni; ++i) {
      const std::size_t v = grids.node(i, j);
      if (fixed(v)) continue;
      const std::size_t s = a.at(i, j);
      a.free[s] = 1;
      a.a[s] = {4.0};
      // Stencil directions E, N, W, S (coefficients 1 + 0, 2, 4, 6) and their grid nodes.
      const std::array<std::pair<int, std::size_t>, 4> sides{{{0, v + 1}, {2, v + ni}, {4, v - 1}, {6, v - ni}}};
      for (const auto& [d, w] : sides)
        if (!fixed(w)) a.a[s][1 + d] = -1.0;
    }
  return a;
}

void follow_moved_nodes(const GridStack& grids, const HorizonGrid& coons, HorizonGrid& g, const std::string& where,
                        const smoothing::GridStencil& stencil) {
  const std::uint32_t ni = grids.ni, nj = grids.nj;
  // The border counter-clockwise from SW.
  std::vector<std::size_t> loop;
  for (std::uint32_t i = 0; i + 1 < ni; ++i) loop.push_back(grids.node(i, 0));
  for (std::uint32_t j = 0; j + 1 < nj; ++j) loop.push_back(grids.node(ni - 1, j));
  for (std::uint32_t i = ni - 1; i > 0; --i) loop.push_back(grids.node(i, nj - 1));
  for (std::uint32_t j = nj - 1; j > 0; --j) loop.push_back(grids.node(0, j));
  std::vector<std::size_t> anchors;
  for (std::size_t k = 0; k < loop.size(); ++k)
    if (g.flags[loop[k]] & (kCorner | kFaultPath)) anchors.push_back(k);
  const auto nl = static_cast<std::int64_t>(loop.size());
  auto at_loop = [&](std::int64_t k) { return loop[static_cast<std::size_t>(((k % nl) + nl) % nl)]; };
  const auto na = static_cast<std::int64_t>(anchors.size());
  // Anchor a's loop index, unwrapped: a = -1 and a >= na are anchors of the loop before and after.
  auto anchor = [&](std::int64_t a) {
    const std::int64_t wraps = a < 0 ? -1 : a / na;
    return static_cast<std::int64_t>(anchors[static_cast<std::size_t>(a - wraps * na)]) + wraps * nl;
  };
  for (std::int64_t a = 0; a < na; ++a) {
    const std::int64_t from = anchor(a), to = anchor(a + 1);
    // The Coons border from the anchor before `from` to the one after `to`: a moved end may have
    // passed its Coons neighbours, and even where the next anchor was on the Coons grid.
    const std::int64_t first = std::max(anchor(a - 1), to - nl), last = std::min(anchor(a + 2), from + nl);
    std::vector<double> s{0.0};  // arc length of the Coons nodes from `first` (index k - first)
    for (std::int64_t k = first + 1; k <= last; ++k)
      s.push_back(s.back() + dist(coons.uv[at_loop(k - 1)], coons.uv[at_loop(k)]));
    auto arc = [&](std::int64_t k) { return s[static_cast<std::size_t>(k - first)]; };
    // The moved ends, as arc lengths along that stretch of the Coons border.
    auto along = [&](const Vec2& p) {
      double best = std::numeric_limits<double>::max(), at = 0;
      for (std::int64_t k = first; k < last; ++k) {
        const Vec2& a0 = coons.uv[at_loop(k)];
        const Vec2& b0 = coons.uv[at_loop(k + 1)];
        const Vec2 d{b0[0] - a0[0], b0[1] - a0[1]};
        const double len2 = d[0] * d[0] + d[1] * d[1];
        const double t = len2 > 0 ? std::clamp(((p[0] - a0[0]) * d[0] + (p[1] - a0[1]) * d[1]) / len2, 0.0, 1.0) : 0.0;
        if (const double e = dist(p, {a0[0] + t * d[0], a0[1] + t * d[1]}); e < best) {
          best = e;
          at = arc(k) + t * (arc(k + 1) - arc(k));
        }
      }
      return at;
    };
    const double s0 = along(g.uv[at_loop(from)]);
    const double s1 = along(g.uv[at_loop(to)]);
    for (std::int64_t k = from + 1; k < to; ++k) {
      const double target = s0 + ((arc(k) - arc(from)) / (arc(to) - arc(from))) * (s1 - s0);
      std::int64_t m = first + 1;
      while (m < last && arc(m) < target) ++m;
      const Vec2& a0 = coons.uv[at_loop(m - 1)];
      const Vec2& b0 = coons.uv[at_loop(m)];
      const double span = arc(m) - arc(m - 1);
      const double f = span > 0 ? std::clamp((target - arc(m - 1)) / span, 0.0, 1.0) : 0.0;
      g.uv[at_loop(k)] = {a0[0] + f * (b0[0] - a0[0]), a0[1] + f * (b0[1] - a0[1])};
    }
  }
  // Interior: Laplace of the displacement, fixed on the border and the fault chains, by the structured
  // multigrid: its time grows linearly with the nodes, a sparse factorisation's faster.
  smoothing::GridField b = stencil.field(), x = stencil.field();
  for (std::uint32_t j = 1; j + 1 < nj; ++j)
    for (std::uint32_t i = 1; i + 1 < ni; ++i) {
      const std::size_t s = stencil.at(i, j);
      if (!stencil.free[s]) continue;
      const std::size_t v = grids.node(i, j);
      for (const std::size_t w : {v - 1, v + 1, v - ni, v + ni})
        if (g.flags[w] & (kBorder | kFaultPath))
          for (int d = 0; d < 2; ++d) b[s][d] += g.uv[w][d] - coons.uv[w][d];
    }
  smoothing::MultigridSettings settings;
  settings.tolerance = kFollowTolerance;
  if (!smoothing::solve_multigrid(stencil, b, x, settings).converged && !smoothing::solve_ldlt(stencil, b, x))
    throw std::runtime_error(where + ": the grid-follow system is singular");
  for (std::uint32_t j = 1; j + 1 < nj; ++j)
    for (std::uint32_t i = 1; i + 1 < ni; ++i)
      if (const std::size_t s = stencil.at(i, j); stencil.free[s]) {
        const std::size_t v = grids.node(i, j);
        g.uv[v] = {coons.uv[v][0] + x[s][0], coons.uv[v][1] + x[s][1]};
      }
  for (std::uint32_t j = 0; j + 1 < nj; ++j)
    for (std::uint32_t i = 0; i + 1 < ni; ++i) {
      const std::array<const Vec2*, 4> c{&g.uv[grids.node(i, j)], &g.uv[grids.node(i + 1, j)],
                                         &g.uv[grids.node(i + 1, j + 1)], &g.uv[grids.node(i, j + 1)]};
      for (int k = 0; k < 4; ++k)
        if (!(cross(*c[k], *c[(k + 1) % 4], *c[(k + 3) % 4]) > 0)) {
          char buffer[400];
          std::snprintf(buffer, sizeof buffer,
                        ": following the shared fault chains folds quad (%u,%u) near uv (%.6g, %.6g): a fault's trace "
                        "moves too far between horizons for one grid line to follow it; try other cells, or "
                        "placement: per_horizon (assemblers.columns then fills fault bands)",
                        i, j, (*c[0])[0], (*c[0])[1]);
          throw SharedChainsFold(where + buffer);
        }
    }
}

// One round of matching every horizon's fault paths on the grids as they are.
class FaultMatching {
 public:
  FaultMatching(const GridStack& grids, const MatchSettings& settings, MatchReport& report,
                std::optional<Refinement>& wish)
      : grids_(grids),
        settings_(settings),
        report_(report),
        wish_(wish),
        unfolded_(*grids.unfolded),
        model_(*grids.model),
        nh_(grids.horizons.size()),
        out_(grids),
        scratch_(nh_) {}

  GridStack run() {
    if (!settings_.shared) {
      for (std::size_t h = 0; h < nh_; ++h) match_per_horizon(h);
      return std::move(out_);
    }
    check_shared_supported();
    const auto references = shared_references(unfolded_, model_);
    for (const std::int32_t f : references.order) match_reference_chain(f, references);
    report_.moved = 0;
    std::size_t matched = 0;
    try {
      for (std::size_t h = 0; h < nh_; ++h, ++matched) place_shared(h, references);
    } catch (const std::exception&) {
      follow(matched);
      throw;
    }
    follow(nh_);
    return std::move(out_);
  }

 private:
  struct Chain {
    std::vector<std::size_t> nodes;
    std::vector<double> fraction;
    Polyline2 path;  // the reference horizon's trace
  };

  [[nodiscard]] std::string where(std::size_t h) const { return "horizon " + model_.horizons[h].name; }
  [[nodiscard]] const std::string& name(std::int32_t f) const {
    return model_.faults.at(static_cast<std::size_t>(f)).name;
  }

  // The chain of a fault that ends on another must end on a node of the other's chain.
  void check_junction(std::size_t h, const FaultPath& path, std::size_t end, std::int32_t on, const Vec2& junction,
                      const std::vector<std::size_t>& other) const {
    if (std::find(other.begin(), other.end(), end) != other.end()) return;
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, " at uv (%.6g, %.6g)", junction[0], junction[1]);
    throw TooFewNodes(where(h) + ": fault " + name(path.fault) + " ends on fault " + name(on) + buffer +
                          " but its chain of grid nodes does not reach that fault's: refine the grid (cells)",
                      h, junction);
  }

  // Placement per_horizon: every path matched on its own horizon, in junction order.
  void match_per_horizon(std::size_t h) {
    HorizonMatcher matcher(out_, out_.horizons[h], settings_, report_, h, where(h), &wish_);
    std::map<std::int32_t, std::vector<std::size_t>> chains;
    for (const FaultPath* path : junction_order(unfolded_.horizons[h].fault_paths, model_, where(h))) {
      const auto other = chains.find(path->ends_on);
      const auto first = chains.find(path->starts_on);
      auto chain = matcher.match(path->path, path->starts_inside, path->ends_inside,
                                 other != chains.end() ? &other->second : nullptr,
                                 first != chains.end() ? &first->second : nullptr);
      if (chain.size() < 2)
        throw TooFewNodes(
            where(h) + ": fault " + name(path->fault) + " moved fewer than two grid nodes: refine the grid (cells)", h,
            middle_of(path->path));
      if (other != chains.end())
        check_junction(h, *path, chain.back(), path->ends_on, path->path.points.back(), other->second);
      if (first != chains.end())
        check_junction(h, *path, chain.front(), path->starts_on, path->path.points.front(), first->second);
      matcher.wall(chain, static_cast<std::int16_t>(path->fault), name(path->fault));
      auto& nodes = chains[path->fault];  // both halves of a fault cut where it crosses another
      nodes.insert(nodes.end(), chain.begin(), chain.end());
    }
  }

  // What placement shared does not place: crossing faults, and faults with both ends inside or on others.
  void check_shared_supported() const {
    for (std::size_t h = 0; h < nh_; ++h) {
      std::set<std::int32_t> seen;
      for (const auto& path : unfolded_.horizons[h].fault_paths)
        if (!seen.insert(path.fault).second)
          throw SharedChainsFold(where(h) + ": fault " + name(path.fault) +
                                 " crosses another: placement shared does "
                                 "not place crossing faults yet (placement per_horizon does)");
    }
    for (std::size_t h = 0; h < nh_; ++h)
      for (const auto& path : unfolded_.horizons[h].fault_paths)
        if (path.starts_inside || path.starts_on != BorderTag::kNone)
          throw SharedChainsFold(where(h) + ": fault " + name(path.fault) +
                                 " ends inside the horizon or on other faults "
                                 "at both ends: placement shared does not place such a fault yet (placement "
                                 "per_horizon does)");
  }

  // Fault f's chain, matched on a scratch copy of its reference horizon.
  void match_reference_chain(std::int32_t f, const SharedReferences& references) {
    const std::size_t h = references.horizon.at(f);
    if (scratch_[h].uv.empty()) scratch_[h] = grids_.horizons[h];
    HorizonMatcher matcher(out_, scratch_[h], settings_, report_, h, where(h), &wish_);
    const auto host = references.ends_on.find(f);
    const auto other = host != references.ends_on.end() ? chains_.find(host->second) : chains_.end();
    bool found = false;
    for (const auto& path : unfolded_.horizons[h].fault_paths) {
      if (path.fault != f) continue;
      found = true;
      Chain c;
      c.nodes = matcher.match(path.path, path.starts_inside, path.ends_inside,
                              other != chains_.end() ? &other->second.nodes : nullptr);
      if (c.nodes.size() < 2)
        throw TooFewNodes(where(h) + ": fault " + name(f) + " moved fewer than two grid nodes: refine the grid (cells)",
                          h, middle_of(path.path));
      if (other != chains_.end())
        check_junction(h, path, c.nodes.back(), path.ends_on, path.path.points.back(), other->second.nodes);
      c.fraction = HorizonMatcher::fractions(c.nodes, scratch_[h], path.path);
      c.path = path.path;
      chains_[f] = std::move(c);
    }
    if (!found)
      throw std::invalid_argument(where(h) + ": fault " + name(f) + " ends on fault " + name(references.ends_on.at(f)) +
                                  " but does not cut this horizon, where that fault's chain is matched: not "
                                  "supported yet (try placement: per_horizon)");
  }

  // Each grid follows its moved nodes once every horizon is matched, side by side: runs of horizons with
  // the same fixed nodes share one Laplacian stencil. A refusal in the matching of a horizon comes after
  // any fold of the horizons before it, as when they were followed one after another.
  void follow(std::size_t count) {
    if (count == 0) return;
    auto fixed = [&](std::size_t h, std::size_t n) { return out_.horizons[h].flags[n] & (kBorder | kFaultPath); };
    std::vector<std::size_t> runs{0};
    for (std::size_t h = 1; h < count; ++h) {
      bool same = true;
      for (std::size_t n = 0; n < out_.nodes_per_horizon() && same; ++n) same = fixed(h, n) == fixed(h - 1, n);
      if (!same) runs.push_back(h);
    }
    runs.push_back(count);
    // One Laplacian per run in which a grid moved, built side by side; then every grid that moved
    // follows (one with no fault keeps its Coons nodes).
    std::vector<std::uint8_t> moved(count);
    for (std::size_t h = 0; h < count; ++h) moved[h] = out_.horizons[h].uv != grids_.horizons[h].uv;
    std::vector<smoothing::GridStencil> stencils(runs.size() - 1);
    parallel_for(stencils.size(), settings_.threads, [&](std::size_t r) {
      const auto first = std::find(moved.begin() + static_cast<std::ptrdiff_t>(runs[r]),
                                   moved.begin() + static_cast<std::ptrdiff_t>(runs[r + 1]), 1);
      if (first != moved.begin() + static_cast<std::ptrdiff_t>(runs[r + 1])) {
        const auto h = static_cast<std::size_t>(first - moved.begin());
        stencils[r] = follow_stencil(out_, out_.horizons[h]);
      }
    });
    parallel_for(count, settings_.threads, [&](std::size_t h) {
      if (!moved[h]) return;
      const auto r = static_cast<std::size_t>(std::upper_bound(runs.begin(), runs.end(), h) - runs.begin()) - 1;
      follow_moved_nodes(out_, grids_.horizons[h], out_.horizons[h], where(h), stencils[r]);
    });
  }

  // Each end of a fault that reaches the box stays on its side: a border node cannot pass a corner.
  void check_box_ends(std::size_t h, const FaultPath& path, const Chain& c, const Polyline2& own, bool junction,
                      const SharedReferences& references) const {
    for (const auto& [node, end] :
         {std::pair{c.nodes.front(), own.points.front()}, std::pair{c.nodes.back(), own.points.back()}}) {
      if (junction && node == c.nodes.back()) continue;
      const int from = side_of(grids_, node);
      const std::size_t near = nearest_border_node(grids_, grids_.horizons[h], end);
      if (near != node && (grids_.horizons[h].flags[near] & kCorner))
        throw std::invalid_argument(where(h) + ": fault " + name(path.fault) +
                                    " meets the box at a corner here: placement shared cannot move a grid node "
                                    "onto a corner; not supported yet (try other cells, or placement: "
                                    "per_horizon)");
      const int to = side_of(grids_, near);
      if (from >= 0 && to >= 0 && from != to)
        throw std::invalid_argument(where(h) + ": fault " + name(path.fault) + " reaches the " + kSides[to] +
                                    " side of the box here but the " + kSides[from] + " side on horizon " +
                                    model_.horizons[references.horizon.at(path.fault)].name +
                                    ": placement shared cannot follow it round a corner; not supported yet "
                                    "(try other cells, or placement: per_horizon)");
    }
  }

  // Placement shared: horizon h takes every fault's chain, placed on its own trace.
  void place_shared(std::size_t h, const SharedReferences& references) {
    HorizonGrid& g = out_.horizons[h];
    HorizonMatcher matcher(out_, g, settings_, report_, h, where(h));
    std::vector<std::pair<std::size_t, Vec2>> junctions;  // node, where on this horizon
    for (const auto& path : unfolded_.horizons[h].fault_paths) {
      const Chain& c = chains_.at(path.fault);
      if (!path.ends_inside) {
        const bool junction = path.ends_on != BorderTag::kNone;  // the chain's last node is the other fault's
        const Polyline2 own = junction ? path.path : oriented_like(path.path, c.path);
        check_box_ends(h, path, c, own, junction, references);
        if (junction) {  // the other fault's node is the junction: it goes where this horizon's traces meet
          matcher.place({c.nodes.begin(), c.nodes.end() - 1}, {c.fraction.begin(), c.fraction.end() - 1}, own);
          junctions.emplace_back(c.nodes.back(), own.points.back());
        } else {
          matcher.place(c.nodes, c.fraction, own);
        }
        matcher.wall(c.nodes, static_cast<std::int16_t>(path.fault), name(path.fault));
        continue;
      }
      // The part of the chain this horizon's shorter trace reaches, at the same distances from the border.
      const double scale = path_length(c.path) > 0 ? path_length(path.path) / path_length(c.path) : 1.0;
      std::vector<std::size_t> nodes;
      std::vector<double> fraction;
      for (std::size_t k = 0; k < c.nodes.size() && c.fraction[k] <= scale * (1 + 1e-12); ++k) {
        nodes.push_back(c.nodes[k]);
        fraction.push_back(scale > 0 ? std::min(1.0, c.fraction[k] / scale) : 0.0);
      }
      if (nodes.size() < 2) continue;  // the fault barely enters this horizon: too short for the grid
      matcher.place(nodes, fraction, path.path);
      matcher.wall(nodes, static_cast<std::int16_t>(path.fault), name(path.fault));
    }
    // After every chain is placed: the other fault's placement put its node at its own fraction, off the junction.
    for (const auto& [node, at] : junctions) g.uv[node] = at;
  }

  const GridStack& grids_;
  const MatchSettings& settings_;
  MatchReport& report_;
  std::optional<Refinement>& wish_;
  const UnfoldedModel& unfolded_;
  const BasinModel& model_;
  std::size_t nh_;
  GridStack out_;
  std::map<std::int32_t, Chain> chains_;  // placement shared: per fault, its reference chain
  std::vector<HorizonGrid> scratch_;      // the reference horizons the chains are matched on
};

GridStack match_once(const GridStack& grids, const MatchSettings& settings, MatchReport& report,
                     std::optional<Refinement>& wish) {
  return FaultMatching(grids, settings, report, wish).run();
}

}  // namespace

// Matched; where a fault finds too few nodes, the grid is refined there and matched again (a
// column and a row through that cell on every horizon), max_refinements times at most.
GridStack match_fault_paths(const GridStack& grids, const MatchSettings& settings, MatchReport& report) {
  std::optional<GridStack> refined;  // the grids with the lines inserted so far (none: the input, not copied)
  for (std::uint32_t round = 0;; ++round) {
    const GridStack& base = refined ? *refined : grids;
    MatchReport attempt;
    attempt.refined = 2 * round;
    std::optional<Refinement> wish;
    try {
      GridStack out = match_once(base, settings, attempt, wish);
      if (!wish || round == settings.max_refinements) {
        report = attempt;
        return out;
      }
    } catch (const TooFewNodes& few) {
      if (round == settings.max_refinements)
        throw ChainGap(std::string(few.what()) +
                       (round > 0 ? " (after " + std::to_string(2 * round) + " grid lines inserted)" : ""));
      wish = Refinement{few.horizon, few.at};
    }
    const auto [i, j] = cell_containing(base, wish->horizon, wish->at);
    refined = insert_row(insert_column(base, i), j);
  }
}

}  // namespace basinmesh::matching
