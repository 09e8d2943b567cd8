#include "horizon_system.hpp"

#include "horizon_plan.hpp"

#include <cmath>

namespace basinmesh::smoothing {
namespace {

int direction_of(int di, int dj) {
  for (int d = 0; d < 8; ++d)
    if (kStencilDirection[d][0] == di && kStencilDirection[d][1] == dj) return d;
  return -1;
}

// A triangle of the reference triangulation: grid corners (offsets from the quad), the sector
// each uses there, and the share of the weight it carries.
struct Corner {
  int di, dj, sector;
};
struct Piece {
  std::array<Corner, 3> c;
  double share;
};

std::vector<Piece> pieces_of(const std::array<std::int16_t, 4>& walls, bool both_diagonals) {
  if (walls[kDiagonal] >= 0)
    return {{{{{0, 0, 0}, {1, 0, 2}, {1, 1, 5}}}, 1.0}, {{{{0, 0, 1}, {1, 1, 4}, {0, 1, 6}}}, 1.0}};
  if (walls[kAntiDiagonal] >= 0)
    return {{{{{0, 0, 0}, {1, 0, 3}, {0, 1, 6}}}, 1.0}, {{{{1, 0, 2}, {1, 1, 4}, {0, 1, 7}}}, 1.0}};
  const Corner a{0, 0, 0}, b{1, 0, 2}, c{1, 1, 4}, d{0, 1, 6};
  if (!both_diagonals) return {{{a, b, c}, 1.0}, {{a, c, d}, 1.0}};
  return {{{a, b, c}, 0.5}, {{a, c, d}, 0.5}, {{a, b, d}, 0.5}, {{b, c, d}, 0.5}};
}

Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double cross_norm(const Vec3& a, const Vec3& b) {
  return std::hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

class SystemBuilder {
 public:
  SystemBuilder(const GridStack& grids, const HorizonGrid& g, const SmoothSettings& settings)
      : grids_(grids), g_(g), settings_(settings) {}

  HorizonSystem build() const {
    HorizonSystem s;
    s.stencil = GridStencil(grids_.ni, grids_.nj);
    s.rhs = s.stencil.field();
    s.start = s.stencil.field();
    s.symmetric = settings_.weights != Weights::mean_value;
    const auto w = weights(s.negative_weights);
    for (std::uint32_t j = 0; j < grids_.nj; ++j)
      for (std::uint32_t i = 0; i < grids_.ni; ++i) {
        const std::size_t v = grids_.node(i, j), at = s.stencil.at(i, j);
        s.start[at] = s.rhs[at] = {g_.xyz[v][0], g_.xyz[v][1]};
        // A node with no weight at all has nothing to move towards: it stays. Nodes beside a fault
        // path stay unless asked: the cells on a fault pillar are cut into pieces whose shape the
        // assembler checks, and moving their inner corners could fold them.
        s.stencil.free[at] = !(g_.flags[v] & (kBorder | kFaultPath | kCorner | kRigid)) &&
                             (settings_.free_fault_neighbours || !next_to_fault_path(grids_, g_, i, j)) &&
                             w[v] != std::array<double, 8>{};
      }
    // Free rows: the weighted mean of the neighbours.
    for (std::uint32_t j = 0; j < grids_.nj; ++j)
      for (std::uint32_t i = 0; i < grids_.ni; ++i) {
        const std::size_t v = grids_.node(i, j), at = s.stencil.at(i, j);
        if (!s.stencil.free[at]) continue;
        ++s.unknowns;
        auto& row = s.stencil.a[at];
        Pair rhs{0, 0};
        double diagonal = 0;
        for (int d = 0; d < 8; ++d) {
          const double wd = w[v][d];
          if (wd == 0) continue;
          diagonal += wd;
          if (s.stencil.free[at + static_cast<std::size_t>(s.stencil.offset(d))]) {
            row[1 + d] = -wd;
          } else {  // a fixed neighbour: its plan position on the side of this node
            const Vec3& p = neighbour_xyz(i, j, d);
            rhs[0] += wd * p[0];
            rhs[1] += wd * p[1];
          }
        }
        row[0] = diagonal;
        s.rhs[at] = rhs;
      }
    return s;
  }

 private:
  // Directed weights to the 8 neighbours of every node.
  std::vector<std::array<double, 8>> weights(std::size_t& negative) const {
    const std::size_t n = grids_.nodes_per_horizon();
    std::vector<std::array<double, 8>> w(n, std::array<double, 8>{});
    if (settings_.weights == Weights::uniform) {
      for (std::uint32_t j = 0; j < grids_.nj; ++j)
        for (std::uint32_t i = 0; i < grids_.ni; ++i)
          for (const int d : {0, 2, 4, 6}) {
            const int ii = static_cast<int>(i) + kStencilDirection[d][0];
            const int jj = static_cast<int>(j) + kStencilDirection[d][1];
            if (ii >= 0 && jj >= 0 && ii < static_cast<int>(grids_.ni) && jj < static_cast<int>(grids_.nj))
              w[grids_.node(i, j)][d] = 1.0;
          }
      return w;
    }
    auto add = [&](const Corner& from, const Corner& to, std::uint32_t i, std::uint32_t j, double value) {
      const std::size_t v = grids_.node(i + from.di, j + from.dj);
      w[v][direction_of(to.di - from.di, to.dj - from.dj)] += value;
    };
    for (std::uint32_t j = 0; j + 1 < grids_.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids_.ni; ++i)
        for (const Piece& piece : pieces_of(g_.edge_fault[grids_.node(i, j)], settings_.both_diagonals)) {
          std::array<Vec3, 3> p{};
          for (int k = 0; k < 3; ++k) {
            const auto ci = i + static_cast<std::uint32_t>(piece.c[k].di);
            const auto cj = j + static_cast<std::uint32_t>(piece.c[k].dj);
            p[k] = copy_xyz(g_, grids_.node(ci, cj), node_copy(grids_, g_, ci, cj, piece.c[k].sector));
          }
          for (int k = 0; k < 3; ++k) {
            const int a = (k + 1) % 3, b = (k + 2) % 3;
            const Vec3 u = minus(p[a], p[k]), v = minus(p[b], p[k]);
            const double area2 = cross_norm(u, v);
            if (!(area2 > 0)) continue;
            if (settings_.weights == Weights::cotangent) {  // ½ cot of the angle at k, on the opposite edge
              const double half_cot = 0.5 * dot(u, v) / area2 * piece.share;
              add(piece.c[a], piece.c[b], i, j, half_cot);
              add(piece.c[b], piece.c[a], i, j, half_cot);
            } else {  // mean value: tan(α/2) / |edge| on both edges leaving k
              const double t = area2 / (std::sqrt(dot(u, u) * dot(v, v)) + dot(u, v)) * piece.share;
              add(piece.c[k], piece.c[a], i, j, t / std::sqrt(dot(u, u)));
              add(piece.c[k], piece.c[b], i, j, t / std::sqrt(dot(v, v)));
            }
          }
        }
    for (auto& row : w)
      for (double& value : row)
        if (value < 0) {
          ++negative;
          if (settings_.clamp_negative) value = 0;
        }
    return w;
  }

  // The position of node (i,j)'s neighbour in direction d, on (i,j)'s side of any fault.
  [[nodiscard]] const Vec3& neighbour_xyz(std::uint32_t i, std::uint32_t j, int d) const {
    const auto ii = static_cast<std::uint32_t>(static_cast<int>(i) + kStencilDirection[d][0]);
    const auto jj = static_cast<std::uint32_t>(static_cast<int>(j) + kStencilDirection[d][1]);
    // Seen from the neighbour, this node lies in direction d + 4: use a sector next to it.
    const int back = (d + 4) % 8;
    for (const int sector : {back, (back + 7) % 8})
      if (sector_inside(ii, jj, sector))
        return copy_xyz(g_, grids_.node(ii, jj), node_copy(grids_, g_, ii, jj, sector));
    return g_.xyz[grids_.node(ii, jj)];
  }

  [[nodiscard]] bool sector_inside(std::uint32_t i, std::uint32_t j, int s) const {
    for (const int d : {s, (s + 1) % 8}) {
      const int ii = static_cast<int>(i) + kStencilDirection[d][0], jj = static_cast<int>(j) + kStencilDirection[d][1];
      if (ii < 0 || jj < 0 || ii >= static_cast<int>(grids_.ni) || jj >= static_cast<int>(grids_.nj)) return false;
    }
    return true;
  }

  const GridStack& grids_;
  const HorizonGrid& g_;
  const SmoothSettings& settings_;
};

}  // namespace

HorizonSystem horizon_system(const GridStack& grids, const HorizonGrid& g, const SmoothSettings& settings) {
  return SystemBuilder(grids, g, settings).build();
}

}  // namespace basinmesh::smoothing
