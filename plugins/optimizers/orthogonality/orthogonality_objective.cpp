#include "orthogonality_objective.hpp"

#include <basinmesh/parallel.hpp>
#include "quad_pieces.hpp"

#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/data/grid_quality.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace basinmesh::optimization {
namespace {

// The corner term (cos^2 + e2)^p - e2^p of the angle at o between a and b, and its gradient in
// o, a, b. With p = 1/2 and e2 > 0 it is a smoothed |cos|: the descent then prefers a few bent
// corners to many slightly bent ones (|x| is smooth nowhere near 0, and most corners of a Coons
// grid are right angles).
struct CornerTerm {
  double value;
  double cos2;  // cos^2 of the angle itself
  Vec3 go, ga, gb;
};

// F(x) = (x + e2)^p - e2^p, and F'(x); p = 1/2 (the default) without pow.
double shaped(double x, double p, double e2) {
  if (p == 1) return x;
  if (p == 0.5) return std::sqrt(x + e2) - std::sqrt(e2);
  return std::pow(x + e2, p) - std::pow(e2, p);
}
double shaped_slope(double x, double p, double e2) {
  if (p == 1) return 1;
  if (p == 0.5) return 0.5 / std::sqrt(x + e2);
  return p * std::pow(x + e2, p - 1);
}
CornerTerm corner_term(const Vec3& o, const Vec3& a, const Vec3& b, double p, double e2, bool with_gradient) {
  const Vec3 u{a[0] - o[0], a[1] - o[1], a[2] - o[2]}, w{b[0] - o[0], b[1] - o[1], b[2] - o[2]};
  const double s = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const double ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  const double f = s * s / (uu * ww);
  CornerTerm t{shaped(f, p, e2), f, {}, {}, {}};
  if (!with_gradient || f < 1e-300) return t;  // at a right angle the gradient is 0 (for p >= 1/2)
  // d f / d u = 2 s / (U W) (w - s / U u), and symmetrically in w; d F = F'(f) d f.
  const double k = shaped_slope(f, p, e2) * 2 * s / (uu * ww);
  for (int d = 0; d < 3; ++d) {
    t.ga[d] = k * (w[d] - s / uu * u[d]);
    t.gb[d] = k * (u[d] - s / ww * w[d]);
    t.go[d] = -(t.ga[d] + t.gb[d]);
  }
  return t;
}

}  // namespace

OrthogonalityObjective::OrthogonalityObjective(const GridStack& grids,
                                               const std::vector<std::vector<std::uint8_t>>& free,
                                               const ObjectiveWeights& weights)
    : weights_(weights),
      quads_(grids.horizons.size()),
      triangles_(grids.horizons.size()),
      cells_(grids.horizons.size()) {
  const std::size_t nh = grids.horizons.size(), n = grids.nodes_per_horizon();
  std::vector<std::vector<std::int32_t>> var(nh, std::vector<std::int32_t>(n, -1));
  for (std::size_t h = 0; h < nh; ++h)
    for (std::size_t v = 0; v < n; ++v)
      if (free[h][v]) {
        var[h][v] = static_cast<std::int32_t>(nodes_.size());
        nodes_.push_back({static_cast<std::uint32_t>(h), v});
        const Vec3& p = grids.horizons[h].xyz[v];
        base_.push_back(p);
        slope_.push_back({0, 0});
        start_.push_back({p[0], p[1]});
      }
  double length = 0, worst_cos = 0;  // the start's worst corner over every whole quad
  std::size_t edges = 0;
  for (std::size_t h = 0; h < nh; ++h) {
    const HorizonGrid& g = grids.horizons[h];
    for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
        auto corner = [&](const CornerAt& c) {
          const std::size_t v = grids.node(i + c.di, j + c.dj);
          return Corner{var[h][v], copy_xyz(g, v, node_copy(grids, g, i + c.di, j + c.dj, c.sector))};
        };
        const auto& walls = g.edge_fault[grids.node(i, j)];
        if (walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0) {
          for (const auto& piece : walls[kDiagonal] >= 0 ? kDiagonalPieces : kAntiDiagonalPieces) {
            const Triangle t{{corner(piece[0]), corner(piece[1]), corner(piece[2])}};
            if (t.c[0].var >= 0 || t.c[1].var >= 0 || t.c[2].var >= 0) triangles_[h].push_back(t);
          }
          continue;
        }
        Quad q{{corner(kWhole[0]), corner(kWhole[1]), corner(kWhole[2]), corner(kWhole[3])}};
        for (int k = 0; k < 4; ++k)
          worst_cos = std::max(
              worst_cos,
              std::sqrt(corner_term(q.c[k].fixed, q.c[(k + 1) % 4].fixed, q.c[(k + 3) % 4].fixed, 1, 0, false).cos2));
        for (int k = 0; k < 4; ++k) {
          const Vec3& a = q.c[k].fixed;
          const Vec3& b = q.c[(k + 1) % 4].fixed;
          length += std::hypot(a[0] - b[0], a[1] - b[1]);
          ++edges;
        }
        if (q.c[0].var >= 0 || q.c[1].var >= 0 || q.c[2].var >= 0 || q.c[3].var >= 0) quads_[h].push_back(q);
      }
  }
  if (edges && length > 0) h_ = length / static_cast<double>(edges);
  pull_ = weights.stiffness / (h_ * h_);
  // The floors: no quad's orthogonality below the start's worst (|cos| grows with |theta - 90deg|),
  // no column cell's scaled Jacobian below kCellFloor or its own start; the start's rounding kept in.
  for (auto& quads : quads_)
    for (Quad& q : quads) {
      q.cos_max = worst_cos + 1e-12;
      if (weights.orthogonality_floor <= 0) continue;
      // orthogonality >= f is every corner within (1 - f) 90 degrees of a right angle: |cos| <= sin.
      double own = 0;
      for (int k = 0; k < 4; ++k)
        own = std::max(
            own,
            std::sqrt(corner_term(q.c[k].fixed, q.c[(k + 1) % 4].fixed, q.c[(k + 3) % 4].fixed, 1, 0, false).cos2));
      const double floor = std::sin((1 - std::min(weights.orthogonality_floor, 1.0)) * std::numbers::pi / 2);
      if (own <= floor) q.cos_max = std::min(q.cos_max, floor + 1e-12);
    }
  // Column cells with a free corner.
  for (std::size_t h = 0; h + 1 < nh; ++h)
    for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
        const auto corners = column_cell(grids, h, i, j);
        if (!corners) continue;
        Hexahedron cell;
        bool moves = false;
        for (int k = 0; k < 8; ++k) {
          const CornerAt& c = kWhole[k % 4];
          cell.c[k] = Corner{var[k < 4 ? h + 1 : h][grids.node(i + c.di, j + c.dj)], (*corners)[k]};
          moves = moves || cell.c[k].var >= 0;
        }
        if (!moves) continue;
        const double start = scaled_jacobian(CellType::hexahedron, *corners);
        if (!(start > 0)) continue;  // not a hexahedron the assembler builds (it cuts or collapses it)
        cell.floor = std::min(kCellFloor, start - 1e-12);
        cells_[h].push_back(cell);
      }
  // Column edges with a free end.
  for (std::size_t h = 0; weights.verticality > 0 && h + 1 < nh; ++h) {
    const HorizonGrid& top = grids.horizons[h];
    const HorizonGrid& bottom = grids.horizons[h + 1];
    for (std::uint32_t j = 0; j < grids.nj; ++j)
      for (std::uint32_t i = 0; i < grids.ni; ++i) {
        const std::size_t v = grids.node(i, j);
        if (var[h][v] < 0 && var[h + 1][v] < 0) continue;
        // An end on a fault has several copies: the edge goes to the one on the side of the
        // node's first sector inside the grid, as grid_quality measures it.
        const auto [a, b] = column_edge(grids, top, bottom, i, j);
        const double dz = a[2] - b[2];
        if (!(std::abs(dz) > 1e-9 * h_)) continue;
        const double dx = a[0] - b[0], dy = a[1] - b[1];
        const double start = (dx * dx + dy * dy) / (dz * dz);
        const double ceiling = weights.tilt_ceiling < 90
                                   ? std::pow(std::tan(weights.tilt_ceiling * std::numbers::pi / 180), 2)
                                   : std::numeric_limits<double>::infinity();
        auto end = [&](const HorizonGrid& g, std::size_t horizon, const Vec3& at) {
          return Corner{node_copy_count(grids, g, i, j) == 1 ? var[horizon][v] : -1, at};
        };
        columns_.push_back({end(top, h, a), end(bottom, h + 1, b), 1 / (dz * dz),
                            start <= ceiling ? ceiling * (1 + 1e-12) : std::numeric_limits<double>::infinity()});
      }
  }
}

void OrthogonalityObjective::linearise(std::size_t k, const Vec3& base, const Vec2& slope) {
  base_[k] = base;
  slope_[k] = slope;
}

std::vector<double> OrthogonalityObjective::variables() const {
  std::vector<double> z(2 * nodes_.size());
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    z[2 * k] = base_[k][0];
    z[2 * k + 1] = base_[k][1];
  }
  return z;
}

Vec3 OrthogonalityObjective::at(const Corner& c, const std::vector<double>& z) const {
  if (c.var < 0) return c.fixed;
  const auto k = static_cast<std::size_t>(c.var);
  const double x = z[2 * k], y = z[2 * k + 1];
  return {x, y, base_[k][2] + slope_[k][0] * (x - base_[k][0]) + slope_[k][1] * (y - base_[k][1])};
}

bool OrthogonalityObjective::admissible_cells(std::size_t horizon, const std::vector<double>& z) const {
  for (const Triangle& t : triangles_[horizon])
    if (!(plan_turn(at(t.c[0], z), at(t.c[1], z), at(t.c[2], z)) > 0)) return false;
  for (const Hexahedron& c : cells_[horizon])
    if (!(min_scaled_jacobian(c, z) >= c.floor)) return false;
  return true;
}

double OrthogonalityObjective::min_scaled_jacobian(const Hexahedron& c, const std::vector<double>& z) const {
  std::array<Vec3, 8> p{};
  for (int k = 0; k < 8; ++k) p[k] = at(c.c[k], z);
  return scaled_jacobian(CellType::hexahedron, p);
}

std::optional<std::array<Vec3, 8>> column_cell(const GridStack& grids, std::size_t upper, std::uint32_t i,
                                               std::uint32_t j) {
  std::array<Vec3, 8> p{};
  for (int k = 0; k < 8; ++k) {
    const CornerAt& c = kWhole[k % 4];
    const HorizonGrid& g = grids.horizons[k < 4 ? upper + 1 : upper];
    const auto& walls = g.edge_fault[grids.node(i, j)];
    if (node_copy_count(grids, g, i + c.di, j + c.dj) != 1 || walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0)
      return std::nullopt;
    p[k] = g.xyz[grids.node(i + c.di, j + c.dj)];
  }
  return p;
}

double OrthogonalityObjective::corner_sum(std::size_t horizon, const std::vector<double>& z, std::vector<double>* g,
                                          bool check) const {
  double sum = 0;
  const double p = weights_.exponent, e2 = weights_.epsilon * weights_.epsilon;
  for (const Quad& q : quads_[horizon]) {
    std::array<Vec3, 4> x{};
    for (int k = 0; k < 4; ++k) x[k] = at(q.c[k], z);
    std::array<CornerTerm, 4> t{};
    double cos2 = 0;  // over the quad's four corners, for per_quad
    for (int k = 0; k < 4; ++k) {
      const int a = (k + 1) % 4, b = (k + 3) % 4;
      t[k] = weights_.per_quad ? corner_term(x[k], x[a], x[b], 1, 0, g != nullptr)
                               : corner_term(x[k], x[a], x[b], p, e2, g != nullptr);
      // Folded in plan, or bent past the floor (|cos| grows with |theta - 90deg|).
      if (check && (!(plan_turn(x[k], x[a], x[b]) > 0) || !(t[k].cos2 <= q.cos_max * q.cos_max)))
        return std::numeric_limits<double>::infinity();
      cos2 += t[k].cos2;
      if (!weights_.per_quad) sum += t[k].value;
    }
    if (weights_.per_quad) sum += shaped(cos2, p, e2);
    if (!g) continue;
    const double scale = weights_.per_quad ? shaped_slope(cos2, p, e2) : 1;  // d F(sum cos^2) = F' d sum
    for (int k = 0; k < 4; ++k) {
      // Into the plan variables: the height moves with them along the linearised horizon.
      auto add = [&](const Corner& c, const Vec3& gp) {
        if (c.var < 0) return;
        const auto n = static_cast<std::size_t>(c.var);
        (*g)[2 * n] += scale * (gp[0] + slope_[n][0] * gp[2]);
        (*g)[2 * n + 1] += scale * (gp[1] + slope_[n][1] * gp[2]);
      };
      add(q.c[k], t[k].go);
      add(q.c[(k + 1) % 4], t[k].ga);
      add(q.c[(k + 3) % 4], t[k].gb);
    }
  }
  return sum;
}

double OrthogonalityObjective::column_sum(const std::vector<double>& z, std::vector<double>* g, bool check) const {
  const double p = weights_.exponent, e2 = weights_.tilt_epsilon * weights_.tilt_epsilon;
  double sum = 0;
  for (const Column& c : columns_) {
    const Vec3 a = at(c.top, z), b = at(c.bottom, z);
    const double dx = a[0] - b[0], dy = a[1] - b[1];
    const double t2 = (dx * dx + dy * dy) * c.inverse_dz2;  // tan^2 of the tilt
    if (check && !(t2 <= c.max_t2)) return std::numeric_limits<double>::infinity();
    sum += weights_.verticality * shaped(t2, p, e2);
    if (!g) continue;
    // d/dxy of F(t2) = F'(t2) 2 dxy / dz^2, F as for the corners.
    const double k = weights_.verticality * shaped_slope(t2, p, e2) * 2 * c.inverse_dz2;
    for (const auto& [corner, sign] : {std::pair{&c.top, 1.0}, std::pair{&c.bottom, -1.0}}) {
      if (corner->var < 0) continue;
      const auto n = static_cast<std::size_t>(corner->var);
      (*g)[2 * n] += sign * k * dx;
      (*g)[2 * n + 1] += sign * k * dy;
    }
  }
  return sum;
}

double OrthogonalityObjective::pull_sum(const std::vector<double>& z, std::vector<double>* g) const {
  double sum = 0;
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const double dx = z[2 * k] - start_[k][0], dy = z[2 * k + 1] - start_[k][1];
    sum += pull_ * (dx * dx + dy * dy);
    if (!g) continue;
    (*g)[2 * k] += 2 * pull_ * dx;
    (*g)[2 * k + 1] += 2 * pull_ * dy;
  }
  return sum;
}

double OrthogonalityObjective::evaluate(const std::vector<double>& z, std::vector<double>* g) const {
  const std::size_t nh = quads_.size();
  std::vector<double> sums(nh, 0.0);
  std::vector<std::uint8_t> folds(nh, 0);
  if (g) g->assign(z.size(), 0.0);
  parallel_for(nh, weights_.threads, [&](std::size_t h) {
    sums[h] = corner_sum(h, z, g, true);  // each horizon writes only its own variables
    folds[h] = !std::isfinite(sums[h]) || !admissible_cells(h, z);
  });
  double sum = 0;
  for (std::size_t h = 0; h < nh; ++h) {
    if (folds[h]) return std::numeric_limits<double>::infinity();
    sum += sums[h];
  }
  return sum + column_sum(z, g, true) + pull_sum(z, g);
}

double OrthogonalityObjective::value(const std::vector<double>& z) const { return evaluate(z, nullptr); }

double OrthogonalityObjective::gradient(const std::vector<double>& z, std::vector<double>& g) const {
  return evaluate(z, &g);
}

OrthogonalityObjective::Terms OrthogonalityObjective::terms(const std::vector<double>& z) const {
  Terms t;
  for (std::size_t h = 0; h < quads_.size(); ++h) t.corners += corner_sum(h, z, nullptr, false);
  t.columns = column_sum(z, nullptr, false);
  return t;
}

std::size_t OrthogonalityObjective::hold(const std::vector<double>& z, std::vector<double>& g) const {
  std::size_t held = 0;
  bool moved = false;  // whether the element being held still moved
  auto zero = [&](const Corner& c) {
    if (c.var < 0) return;
    double* d = &g[2 * static_cast<std::size_t>(c.var)];
    moved = moved || d[0] != 0 || d[1] != 0;
    d[0] = d[1] = 0;
  };
  for (std::size_t h = 0; h < quads_.size(); ++h) {
    for (const Quad& q : quads_[h]) {
      std::array<Vec3, 4> x{};
      for (int k = 0; k < 4; ++k) x[k] = at(q.c[k], z);
      bool past = false;
      for (int k = 0; k < 4 && !past; ++k) {
        const int a = (k + 1) % 4, b = (k + 3) % 4;
        past = !(plan_turn(x[k], x[a], x[b]) > 0) ||
               !(corner_term(x[k], x[a], x[b], 1, 0, false).cos2 <= q.cos_max * q.cos_max);
      }
      if (!past) continue;
      moved = false;
      for (const Corner& c : q.c) zero(c);
      held += moved;
    }
    for (const Triangle& t : triangles_[h])
      if (!(plan_turn(at(t.c[0], z), at(t.c[1], z), at(t.c[2], z)) > 0)) {
        moved = false;
        for (const Corner& c : t.c) zero(c);
        held += moved;
      }
    for (const Hexahedron& c : cells_[h])
      if (!(min_scaled_jacobian(c, z) >= c.floor)) {
        moved = false;
        for (const Corner& k : c.c) zero(k);
        held += moved;
      }
  }
  for (const Column& c : columns_) {
    const Vec3 a = at(c.top, z), b = at(c.bottom, z);
    const double dx = a[0] - b[0], dy = a[1] - b[1];
    if (!((dx * dx + dy * dy) * c.inverse_dz2 <= c.max_t2)) {
      moved = false;
      zero(c.top);
      zero(c.bottom);
      held += moved;
    }
  }
  return held;
}

}  // namespace basinmesh::optimization
