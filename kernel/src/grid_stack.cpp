#include <basinmesh/data/grid_stack.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace basinmesh {
namespace {

// Which of the eight sectors around node (i,j) exist and which of the eight
// directions is a fault edge: everything node_copy needs.
struct Star {
  std::array<bool, 8> sector{};
  std::array<bool, 8> wall{};
};

Star star_of(const GridStack& grids, const HorizonGrid& grid, std::uint32_t i, std::uint32_t j) {
  const bool e = i + 1 < grids.ni;
  const bool w = i > 0;
  const bool n = j + 1 < grids.nj;
  const bool s = j > 0;
  Star star;
  const std::array<bool, 4> quad{e && n, w && n, w && s, e && s};  // NE, NW, SW, SE of the node
  for (int q = 0; q < 4; ++q) star.sector[2 * q] = star.sector[2 * q + 1] = quad[q];
  if (grid.edge_fault.empty()) return star;
  auto fault = [&](std::uint32_t ii, std::uint32_t jj, GridEdge edge) {
    return grid.edge_fault[grids.node(ii, jj)][edge] >= 0;
  };
  star.wall[0] = e && fault(i, j, kEast);
  star.wall[1] = quad[0] && fault(i, j, kDiagonal);
  star.wall[2] = n && fault(i, j, kNorth);
  star.wall[3] = quad[1] && fault(i - 1, j, kAntiDiagonal);
  star.wall[4] = w && fault(i - 1, j, kEast);
  star.wall[5] = quad[2] && fault(i - 1, j - 1, kDiagonal);
  star.wall[6] = s && fault(i, j - 1, kNorth);
  star.wall[7] = quad[3] && fault(i, j - 1, kAntiDiagonal);
  return star;
}

// Group of every sector (-1 where the sector does not exist).
std::array<int, 8> groups_of(const Star& star) {
  auto cut = [&](int d) { return star.wall[d] || star.sector[d] != star.sector[(d + 7) % 8]; };
  std::array<int, 8> group{};
  group.fill(-1);
  int first = -1;
  for (int d = 0; d < 8 && first < 0; ++d)
    if (cut(d)) first = d;
  if (first < 0) {  // nothing cuts the star: one group
    for (int s = 0; s < 8; ++s)
      if (star.sector[s]) group[s] = 0;
    return group;
  }
  int g = -1;
  for (int t = 0; t < 8; ++t) {
    const int d = (first + t) % 8;
    if (!star.sector[d]) continue;
    if (cut(d)) ++g;
    group[d] = g;
  }
  return group;
}

}  // namespace

std::uint8_t node_copy(const GridStack& grids, const HorizonGrid& grid, std::uint32_t i, std::uint32_t j, int sector) {
  const auto group = groups_of(star_of(grids, grid, i, j));
  if (sector < 0 || sector > 7 || group[sector] < 0)
    throw std::out_of_range("node_copy: sector " + std::to_string(sector) + " of node (" + std::to_string(i) + "," +
                            std::to_string(j) + ") is outside the grid");
  return static_cast<std::uint8_t>(group[sector]);
}

std::uint8_t node_copy_count(const GridStack& grids, const HorizonGrid& grid, std::uint32_t i, std::uint32_t j) {
  const auto group = groups_of(star_of(grids, grid, i, j));
  return static_cast<std::uint8_t>(*std::max_element(group.begin(), group.end()) + 1);
}

namespace {
const SplitCopy& find_copy(const HorizonGrid& grid, std::size_t node, std::uint8_t copy) {
  const auto it = std::lower_bound(grid.splits.begin(), grid.splits.end(), std::pair{node, copy},
                                   [](const SplitCopy& c, const std::pair<std::size_t, std::uint8_t>& key) {
                                     return std::pair<std::size_t, std::uint8_t>{c.node, c.copy} < key;
                                   });
  if (it == grid.splits.end() || it->node != node || it->copy != copy)
    throw std::out_of_range("grid node " + std::to_string(node) + " has no copy " + std::to_string(copy));
  return *it;
}
}  // namespace

const Vec3& copy_xyz(const HorizonGrid& grid, std::size_t node, std::uint8_t copy) {
  return copy == 0 ? grid.xyz[node] : find_copy(grid, node, copy).xyz;
}

std::int32_t copy_block(const HorizonGrid& grid, std::size_t node, std::uint8_t copy) {
  return copy == 0 ? grid.block[node] : find_copy(grid, node, copy).block;
}

bool fault_walls_move(const GridStack& grids) {
  // Walls that only grow or shrink along one chain (a fault tip moving between horizons) still
  // meet on pillars; a fault whose walls over all horizons are not one chain moves.
  const std::size_t nf = grids.model->faults.size();
  std::vector<std::map<std::size_t, std::set<std::size_t>>> next(nf);
  for (const auto& g : grids.horizons)
    for (std::uint32_t j = 0; j < grids.nj; ++j)
      for (std::uint32_t i = 0; i < grids.ni; ++i) {
        const std::size_t n = grids.node(i, j);
        for (int e = 0; e < 4; ++e) {
          const std::int16_t f = g.edge_fault[n][e];
          if (f < 0 || static_cast<std::size_t>(f) >= nf) continue;
          const std::size_t a = e == kAntiDiagonal ? grids.node(i + 1, j) : n;
          const std::size_t b = e == kEast       ? grids.node(i + 1, j)
                                : e == kNorth    ? grids.node(i, j + 1)
                                : e == kDiagonal ? grids.node(i + 1, j + 1)
                                                 : grids.node(i, j + 1);
          next[static_cast<std::size_t>(f)][a].insert(b);
          next[static_cast<std::size_t>(f)][b].insert(a);
        }
      }
  for (const auto& fault : next) {
    std::size_t ends = 0;
    for (const auto& [n, to] : fault) {
      if (to.size() > 2) return true;
      ends += to.size() == 1 ? 1 : 0;
    }
    if (ends > 2) return true;
  }
  return false;
}

std::array<Vec3, 4> quad_corners(const GridStack& grids, const HorizonGrid& grid, std::uint32_t i, std::uint32_t j) {
  const std::array<std::pair<std::uint32_t, std::uint32_t>, 4> at{{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
  std::array<Vec3, 4> p{};
  for (int k = 0; k < 4; ++k)
    p[k] =
        copy_xyz(grid, grids.node(at[k].first, at[k].second), node_copy(grids, grid, at[k].first, at[k].second, 2 * k));
  return p;
}

}  // namespace basinmesh
