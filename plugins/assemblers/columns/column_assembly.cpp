#include "column_assembly.hpp"

#include "fault_conformity.hpp"
#include "lip_welding.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <unordered_map>

namespace basinmesh::assembly {
namespace {

std::string at(const Vec3& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g, %.6g)", p[0], p[1], p[2]);
  return buffer;
}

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
    for (std::size_t h = 0; h < grids.horizons.size(); ++h) {
      const HorizonGrid& g = grids.horizons[h];
      first_[h].resize(grids.nodes_per_horizon());
      for (std::uint32_t j = 0; j < grids.nj; ++j)
        for (std::uint32_t i = 0; i < grids.ni; ++i) {
          const std::size_t n = grids.node(i, j);
          const std::uint8_t copies = node_copy_count(grids, g, i, j);
          first_[h][n] = static_cast<std::int64_t>(mesh.point_count());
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
          if (copies > 1) alias_[h][n] = std::move(ids);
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

// Where a fault ends inside the model its walls may stop at different places on different
// horizons, but an edge is on one fault or none on every horizon.
void check_walls_agree(const GridStack& grids) {
  const auto& model = *grids.model;
  for (std::size_t n = 0; n < grids.nodes_per_horizon(); ++n)
    for (int e = 0; e < 4; ++e) {
      std::int16_t seen = -1;
      for (std::size_t h = 0; h < grids.horizons.size(); ++h) {
        const std::int16_t f = grids.horizons[h].edge_fault[n][e];
        if (f < 0) continue;
        if (seen >= 0 && f != seen) {
          char buffer[64];
          std::snprintf(buffer, sizeof buffer, "(%zu,%zu)", n % grids.ni, n / grids.ni);
          throw std::invalid_argument("faults " + model.faults[static_cast<std::size_t>(seen)].name + " and " +
                                      model.faults[static_cast<std::size_t>(f)].name + " use the same grid edge at " +
                                      buffer +
                                      " on different horizons: assemblers.columns needs one chain per "
                                      "fault (matchers.nearest placement: shared); cut cells across columns are not "
                                      "supported yet");
        }
        seen = f;
      }
    }
}

// Welding leaves points no cell uses: renumber the rest, keeping their order.
void remove_unused_points(VolumeMesh& mesh) {
  std::vector<std::int64_t> id(mesh.point_count(), -1);
  for (const auto v : mesh.connectivity) id[static_cast<std::size_t>(v)] = 0;
  std::int64_t next = 0;
  std::vector<double> points;
  points.reserve(mesh.points.size());
  for (std::size_t v = 0; v < id.size(); ++v) {
    if (id[v] < 0) continue;
    id[v] = next++;
    points.insert(points.end(), mesh.points.begin() + static_cast<std::ptrdiff_t>(3 * v),
                  mesh.points.begin() + static_cast<std::ptrdiff_t>(3 * v + 3));
  }
  if (next == static_cast<std::int64_t>(mesh.point_count())) return;
  mesh.points = std::move(points);
  for (auto& v : mesh.connectivity) v = id[static_cast<std::size_t>(v)];
  for (auto& v : mesh.face_connectivity) v = id[static_cast<std::size_t>(v)];
}

}  // namespace

VolumeMesh assemble_columns(const GridStack& grids, const AssemblySettings& settings, AssemblyReport& report) {
  if (grids.horizons.size() < 2) throw std::invalid_argument("assemblers.columns needs at least two horizons");
  for (const auto& g : grids.horizons)
    if (g.xyz.size() != grids.nodes_per_horizon())
      throw std::invalid_argument("assemblers.columns needs grids mapped to 3D (a mappers.* stage before it)");
  check_walls_agree(grids);
  const auto& model = *grids.model;
  VolumeMesh mesh;
  mesh.crs = model.crs;
  double extent = 0;
  for (const auto& g : grids.horizons)
    for (const auto& p : g.xyz) extent = std::max({extent, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  const PointIndex index(grids, mesh, 1e-9 * extent);
  const std::size_t nh = grids.horizons.size();
  const std::size_t nf = model.faults.size();

  // A quad a fault crosses diagonally on any horizon is halved in every layer, so that the
  // layers' shared faces stay two triangles where a fault's tip moves between horizons.
  std::vector<std::uint8_t> halved(grids.nodes_per_horizon(), 0);  // 1 diagonal, 2 anti-diagonal
  for (const auto& g : grids.horizons)
    for (std::size_t q = 0; q < grids.nodes_per_horizon(); ++q) {
      const std::uint8_t cut = g.edge_fault[q][kDiagonal] >= 0 ? 1 : g.edge_fault[q][kAntiDiagonal] >= 0 ? 2 : 0;
      if (cut && halved[q] && cut != halved[q])
        throw std::invalid_argument("two faults cross quad (" + std::to_string(q % grids.ni) + "," +
                                    std::to_string(q / grids.ni) + "): crossing faults are not supported yet");
      if (cut) halved[q] = cut;
    }
  std::vector<ColumnCell> cells;
  for (std::size_t k = 0; k + 1 < nh; ++k) {
    const HorizonGrid& top = grids.horizons[k];
    const HorizonGrid& bottom = grids.horizons[k + 1];
    // A layer's walls: the fault edges of its upper or its lower horizon.
    auto wall = [&](std::size_t n, GridEdge e) {
      return top.edge_fault[n][e] >= 0 ? top.edge_fault[n][e] : bottom.edge_fault[n][e];
    };
    for (std::uint32_t j = 0; j + 1 < grids.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids.ni; ++i) {
        const std::size_t q = grids.node(i, j);
        const bool diagonal = halved[q] == 1;
        const bool anti = halved[q] == 2;
        std::vector<Part> parts;
        if (diagonal)
          parts.assign(kDiagonalHalves.begin(), kDiagonalHalves.end());
        else if (anti)
          parts.assign(kAntiHalves.begin(), kAntiHalves.end());
        else
          parts.push_back(kWhole);
        for (const Part& part : parts) {
          ColumnCell cell;
          cell.layer = static_cast<std::int32_t>(k);
          cell.corners = diagonal || anti ? 3 : 4;
          for (int c = 0; c < cell.corners; ++c) {
            const std::uint32_t ci = i + part[c].di, cj = j + part[c].dj;
            cell.node[c] = grids.node(ci, cj);
            cell.up[c] = index.id(k, ci, cj, part[c].sector);
            cell.down[c] = index.id(k + 1, ci, cj, part[c].sector);
            if (!(mesh.points[3 * cell.up[c] + 2] > mesh.points[3 * cell.down[c] + 2])) {
              const Vec3 p{mesh.points[3 * cell.up[c]], mesh.points[3 * cell.up[c] + 1],
                           mesh.points[3 * cell.up[c] + 2]};
              throw std::invalid_argument("layer " + std::to_string(k + 1) + " (" + model.horizons[k].name + " to " +
                                          model.horizons[k + 1].name + ") has no thickness at " + at(p) +
                                          ": pinch-outs and crossing horizons are not supported yet");
            }
          }
          // What each side of the plan polygon lies on: a fault, a box side, or nothing.
          for (int e = 0; e < cell.corners; ++e) {
            const Corner& a = part[e];
            const Corner& b = part[(e + 1) % cell.corners];
            const std::uint32_t ia = i + a.di, ja = j + a.dj, ib = i + b.di, jb = j + b.dj;
            std::int16_t fault = -1;
            if (ja == jb)
              fault = wall(grids.node(std::min(ia, ib), ja), kEast);
            else if (ia == ib)
              fault = wall(grids.node(ia, std::min(ja, jb)), kNorth);
            else
              fault = wall(q, diagonal ? kDiagonal : kAntiDiagonal);
            cell.side_fault[e] = fault;
            cell.side_tag[e] = -1;
            if (fault >= 0)
              cell.side_tag[e] = static_cast<std::int32_t>(nh + static_cast<std::size_t>(fault));
            else if (ja == jb && ja == 0)
              cell.side_tag[e] = static_cast<std::int32_t>(nh + nf + 0);
            else if (ia == ib && ia == grids.ni - 1)
              cell.side_tag[e] = static_cast<std::int32_t>(nh + nf + 1);
            else if (ja == jb && ja == grids.nj - 1)
              cell.side_tag[e] = static_cast<std::int32_t>(nh + nf + 2);
            else if (ia == ib && ia == 0)
              cell.side_tag[e] = static_cast<std::int32_t>(nh + nf + 3);
          }
          const std::size_t n0 = cell.node[0];
          cell.block = copy_block(top, n0, node_copy(grids, top, i + part[0].di, j + part[0].dj, part[0].sector));
          cells.push_back(cell);
        }
      }
  }

  for (const auto& h : model.horizons) mesh.face_tag_names.push_back(h.name);
  for (const auto& f : model.faults) mesh.face_tag_names.push_back(f.name);
  for (const char* side : {"south", "east", "north", "west"}) mesh.face_tag_names.push_back(side);
  std::unordered_map<std::size_t, std::vector<std::int64_t>> pillars;
  for (const std::size_t n : index.split_nodes()) pillars[n] = index.pillar(n);
  // Crossing lips are welded within a fraction of the mean layer thickness.
  double z_top = 0, z_bottom = 0;
  for (const auto& p : grids.horizons.front().xyz) z_top += p[2] / static_cast<double>(grids.nodes_per_horizon());
  for (const auto& p : grids.horizons.back().xyz) z_bottom += p[2] / static_cast<double>(grids.nodes_per_horizon());
  const double layer = (z_top - z_bottom) / static_cast<double>(nh - 1);
  const WeldReport weld = weld_crossing_lips(cells, pillars, settings.weld_tolerance * layer, mesh);
  report.welded = weld.pairs;
  report.largest_weld = weld.largest_move;
  const ConformityReport conformity = emit_cells(cells, pillars, mesh);
  remove_unused_points(mesh);
  report.hexahedra = conformity.hexahedra;
  report.wedges = conformity.wedges;
  report.pyramids = conformity.pyramids;
  report.tetrahedra = conformity.tetrahedra;
  report.split_cells = conformity.split_cells;
  report.fault_faces = conformity.fault_faces;

  // Every cell checked, and its volume summed.
  std::vector<Vec3> corners(8);
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto type = static_cast<CellType>(mesh.cell_types[c]);
    const auto begin = mesh.offsets[c];
    const int count = node_count(type);
    for (int q = 0; q < count; ++q) {
      const auto o = static_cast<std::size_t>(mesh.connectivity[static_cast<std::size_t>(begin + q)]) * 3;
      corners[static_cast<std::size_t>(q)] = {mesh.points[o], mesh.points[o + 1], mesh.points[o + 2]};
    }
    const std::span<const Vec3> view(corners.data(), static_cast<std::size_t>(count));
    const double sj = scaled_jacobian(type, view);
    if (!(sj > 0))
      throw std::invalid_argument("layer " + std::to_string(static_cast<int>(mesh.cell_data[0].values[c]) + 1) +
                                  ": a " + std::string(to_string(type)) + " would be inverted (scaled Jacobian " +
                                  std::to_string(sj) + ") at " + at(corners[0]) + "; nothing was written");
    report.min_scaled_jacobian = std::min(report.min_scaled_jacobian, sj);
    report.volume += cell_volume(type, view);
  }
  return mesh;
}

}  // namespace basinmesh::assembly
