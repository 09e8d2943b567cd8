#pragma once
// What assemblers.columns builds cells from: the corners of a quad's plan polygons (which
// sector of each corner node a cell uses) and the point ids of every node copy.
#include <basinmesh/data/grid_stack.hpp>
#include <basinmesh/data/volume_mesh.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace basinmesh::assembly {

// A corner of a cell's plan polygon: grid offset from the quad's (i,j) and the sector it uses there.
struct Corner {
  std::uint32_t di, dj;
  int sector;
};
using Part = std::array<Corner, 4>;  // 3 corners for a triangle (the fourth unused)

constexpr Part kWhole{{{0, 0, 0}, {1, 0, 2}, {1, 1, 4}, {0, 1, 6}}};
constexpr std::array<Part, 2> kDiagonalHalves{
    {{{{0, 0, 0}, {1, 0, 2}, {1, 1, 5}, {}}}, {{{0, 0, 1}, {1, 1, 4}, {0, 1, 6}, {}}}}};
constexpr std::array<Part, 2> kAntiHalves{
    {{{{0, 0, 0}, {1, 0, 3}, {0, 1, 6}, {}}}, {{{1, 0, 2}, {1, 1, 4}, {0, 1, 7}, {}}}}};

// Point ids: per horizon, per node, its copies in a row. Copies that
// coincide (a fault without throw there) share one point.
class PointIndex {
 public:
  PointIndex(const GridStack& grids, VolumeMesh& mesh, double tolerance) : grids_(grids) {
    first_.resize(grids.horizons.size());
    alias_.resize(grids.horizons.size());
    std::size_t points = mesh.point_count();
    for (const HorizonGrid& g : grids.horizons) points += g.xyz.size() + g.splits.size();
    mesh.points.reserve(3 * points);
    for (std::size_t h = 0; h < grids.horizons.size(); ++h) {
      const HorizonGrid& g = grids.horizons[h];
      first_[h].resize(grids.nodes_per_horizon());
      for (std::uint32_t j = 0; j < grids.nj; ++j)
        for (std::uint32_t i = 0; i < grids.ni; ++i) {
          const std::size_t n = grids.node(i, j);
          const std::uint8_t copies = node_copy_count(grids, g, i, j);
          first_[h][n] = static_cast<std::int64_t>(mesh.point_count());
          if (copies == 1) {  // the common case, without a list of ids
            mesh.add_point(g.xyz[n]);
            continue;
          }
          std::vector<std::int64_t> ids;
          for (std::uint8_t c = 0; c < copies; ++c) {
            const Vec3& p = copy_xyz(g, n, c);
            std::int64_t id = -1;
            for (std::uint8_t e = 0; e < c && id < 0; ++e) {
              const Vec3& q = copy_xyz(g, n, e);
              if (std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) <= tolerance) id = ids[e];
            }
            if (id < 0) {
              id = static_cast<std::int64_t>(mesh.point_count());
              mesh.add_point(p);
            }
            ids.push_back(id);
          }
          alias_[h][n] = std::move(ids);
        }
    }
  }
  [[nodiscard]] std::int64_t id(std::size_t h, std::uint32_t i, std::uint32_t j, int sector) const {
    const std::size_t n = grids_.node(i, j);
    const auto it = alias_[h].find(n);
    if (it == alias_[h].end()) return first_[h][n];
    return it->second[node_copy(grids_, grids_.horizons[h], i, j, sector)];
  }
  // Every point of node n's copies over all horizons (the fault pillar).
  [[nodiscard]] std::vector<std::int64_t> pillar(std::size_t n) const {
    std::vector<std::int64_t> out;
    for (std::size_t h = 0; h < alias_.size(); ++h) {
      const auto it = alias_[h].find(n);
      if (it == alias_[h].end())
        out.push_back(first_[h][n]);
      else
        out.insert(out.end(), it->second.begin(), it->second.end());
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  [[nodiscard]] std::vector<std::size_t> split_nodes() const {
    std::vector<std::size_t> out;
    for (const auto& h : alias_)
      for (const auto& [n, ids] : h) out.push_back(n);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  const GridStack& grids_;
  std::vector<std::vector<std::int64_t>> first_;
  std::vector<std::unordered_map<std::size_t, std::vector<std::int64_t>>> alias_;
};

}  // namespace basinmesh::assembly
