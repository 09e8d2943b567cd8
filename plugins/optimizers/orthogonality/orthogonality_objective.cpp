#include "orthogonality_objective.hpp"

#include <basinmesh/optim/dual.hpp>

#include <cmath>
#include <limits>

namespace basinmesh::optimization {
namespace {

// (di, dj, sector) of a quad's corners as each of its pieces sees them (grid_stack.hpp's sectors).
struct CornerAt {
  std::uint32_t di, dj;
  int sector;
};
constexpr std::array<CornerAt, 4> kWhole{{{0, 0, 0}, {1, 0, 2}, {1, 1, 4}, {0, 1, 6}}};
constexpr std::array<std::array<CornerAt, 3>, 2> kDiagonalPieces{
    {{{{0, 0, 0}, {1, 0, 2}, {1, 1, 5}}}, {{{0, 0, 1}, {1, 1, 4}, {0, 1, 6}}}}};
constexpr std::array<std::array<CornerAt, 3>, 2> kAntiDiagonalPieces{
    {{{{0, 0, 0}, {1, 0, 3}, {0, 1, 6}}}, {{{1, 0, 2}, {1, 1, 4}, {0, 1, 7}}}}};

template <class T>
using Point = std::array<T, 3>;

template <class T>
T turn(const Point<T>& o, const Point<T>& a, const Point<T>& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// cos^2 of the angle at o between a and b, raised to `exponent`.
template <class T>
T corner_term(const Point<T>& o, const Point<T>& a, const Point<T>& b, double exponent) {
  const Point<T> u{a[0] - o[0], a[1] - o[1], a[2] - o[2]}, w{b[0] - o[0], b[1] - o[1], b[2] - o[2]};
  const T uw = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
  const T uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  const T ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  const T c2 = uw * uw / (uu * ww);
  if (exponent == 1) return c2;
  using optim::pow;
  using std::pow;
  return pow(c2, exponent);
}

}  // namespace

OrthogonalityObjective::OrthogonalityObjective(const GridStack& grids, const HorizonGrid& g,
                                               const std::vector<std::uint8_t>& free, double stiffness, double exponent)
    : exponent_(exponent) {
  std::vector<std::int32_t> var(grids.nodes_per_horizon(), -1);
  for (std::size_t v = 0; v < var.size(); ++v)
    if (free[v]) {
      var[v] = static_cast<std::int32_t>(nodes_.size());
      nodes_.push_back(v);
      base_.push_back(g.xyz[v]);
      slope_.push_back({0, 0});
      start_.push_back({g.xyz[v][0], g.xyz[v][1]});
    }
  double length = 0;
  std::size_t edges = 0;
  for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
    for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
      auto corner = [&](const CornerAt& c) {
        const std::size_t v = grids.node(i + c.di, j + c.dj);
        Corner out;
        out.var = var[v];
        out.fixed = copy_xyz(g, v, node_copy(grids, g, i + c.di, j + c.dj, c.sector));
        return out;
      };
      const auto& walls = g.edge_fault[grids.node(i, j)];
      if (walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0) {
        for (const auto& piece : walls[kDiagonal] >= 0 ? kDiagonalPieces : kAntiDiagonalPieces) {
          Triangle t{{corner(piece[0]), corner(piece[1]), corner(piece[2])}};
          if (t.c[0].var >= 0 || t.c[1].var >= 0 || t.c[2].var >= 0) triangles_.push_back(t);
        }
        continue;
      }
      Quad q{{corner(kWhole[0]), corner(kWhole[1]), corner(kWhole[2]), corner(kWhole[3])}};
      for (int k = 0; k < 4; ++k) {
        const Vec3& a = q.c[k].fixed;
        const Vec3& b = q.c[(k + 1) % 4].fixed;
        length += std::hypot(a[0] - b[0], a[1] - b[1]);
        ++edges;
      }
      if (q.c[0].var >= 0 || q.c[1].var >= 0 || q.c[2].var >= 0 || q.c[3].var >= 0) quads_.push_back(q);
    }
  if (edges && length > 0) h_ = length / static_cast<double>(edges);
  pull_ = stiffness / (h_ * h_);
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

bool OrthogonalityObjective::folded(const std::vector<double>& z) const {
  for (const Quad& q : quads_) {
    std::array<Vec3, 4> p{};
    for (int k = 0; k < 4; ++k) p[k] = at(q.c[k], z);
    for (int k = 0; k < 4; ++k)
      if (!(turn(p[k], p[(k + 1) % 4], p[(k + 3) % 4]) > 0)) return true;
  }
  for (const Triangle& t : triangles_)
    if (!(turn(at(t.c[0], z), at(t.c[1], z), at(t.c[2], z)) > 0)) return true;
  return false;
}

double OrthogonalityObjective::corner_sum(const std::vector<double>& z) const {
  double sum = 0;
  for (const Quad& q : quads_) {
    std::array<Vec3, 4> p{};
    for (int k = 0; k < 4; ++k) p[k] = at(q.c[k], z);
    for (int k = 0; k < 4; ++k) sum += corner_term(p[k], p[(k + 1) % 4], p[(k + 3) % 4], exponent_);
  }
  return sum;
}

double OrthogonalityObjective::value(const std::vector<double>& z) const {
  if (folded(z)) return std::numeric_limits<double>::infinity();
  double sum = corner_sum(z);
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const double dx = z[2 * k] - start_[k][0], dy = z[2 * k + 1] - start_[k][1];
    sum += pull_ * (dx * dx + dy * dy);
  }
  return sum;
}

double OrthogonalityObjective::gradient(const std::vector<double>& z, std::vector<double>& g) const {
  using D = optim::Dual<8>;  // a quad's four corners, x and y each
  g.assign(z.size(), 0.0);
  double sum = 0;
  for (const Quad& q : quads_) {
    std::array<Point<D>, 4> p{};
    for (int k = 0; k < 4; ++k) {
      const Vec3 x = at(q.c[k], z);
      if (q.c[k].var < 0) {
        p[k] = {D(x[0]), D(x[1]), D(x[2])};
        continue;
      }
      const auto n = static_cast<std::size_t>(q.c[k].var);
      const D px = D::variable(x[0], 2 * k), py = D::variable(x[1], 2 * k + 1);
      p[k] = {px, py, D(base_[n][2]) + slope_[n][0] * (px - base_[n][0]) + slope_[n][1] * (py - base_[n][1])};
    }
    D total;
    for (int k = 0; k < 4; ++k) total += corner_term(p[k], p[(k + 1) % 4], p[(k + 3) % 4], exponent_);
    sum += total.v;
    for (int k = 0; k < 4; ++k)
      if (q.c[k].var >= 0) {
        const auto n = static_cast<std::size_t>(q.c[k].var);
        g[2 * n] += total.d[static_cast<std::size_t>(2 * k)];
        g[2 * n + 1] += total.d[static_cast<std::size_t>(2 * k + 1)];
      }
  }
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const double dx = z[2 * k] - start_[k][0], dy = z[2 * k + 1] - start_[k][1];
    sum += pull_ * (dx * dx + dy * dy);
    g[2 * k] += 2 * pull_ * dx;
    g[2 * k + 1] += 2 * pull_ * dy;
  }
  return folded(z) ? std::numeric_limits<double>::infinity() : sum;
}

}  // namespace basinmesh::optimization
