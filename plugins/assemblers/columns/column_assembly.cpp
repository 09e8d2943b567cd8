#include "column_assembly.hpp"

#include "column_points.hpp"
#include "fault_bands.hpp"
#include "fault_conformity.hpp"
#include "fault_surface.hpp"
#include "lip_welding.hpp"
#include "sublayers.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <unordered_map>

namespace basinmesh::assembly {
namespace {

// A sub-layer point nearer than this fraction of its cells' thickness to a point of the fault's other side
// is merged with it (snap_sublayer_points): the cut cells between them would be slivers.
constexpr double kSublayerSnap = 0.2;

std::string at(const Vec3& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g, %.6g)", p[0], p[1], p[2]);
  return buffer;
}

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
                                      buffer + " on different horizons (faults that meet?); not supported yet");
        }
        seen = f;
      }
    }
}

// The bands' pyramids (on the faces the column cells share with the bands) and the tagged quad
// faces the bands own; their tetrahedra are the filler's.
// The bands' cells span their layer's cells: each takes the layer's first k.
void add_band_pyramids(const BandSurface& surface, const SubLayerPoints* sublayers, VolumeMesh& mesh) {
  auto& layer = mesh.cell_data[0].values;
  auto& block = mesh.cell_data[1].values;
  auto& k = mesh.cell_data[2].values;
  for (const BandPyramid& p : surface.pyramids) {
    mesh.add_cell(CellType::pyramid, {p.nodes[0], p.nodes[1], p.nodes[2], p.nodes[3], p.nodes[4]});
    layer.push_back(p.layer);
    block.push_back(p.block);
    k.push_back(sublayers ? sublayers->first_k(p.layer) : p.layer);
  }
  for (const auto& [q, tag] : surface.quad_faces) {
    mesh.face_connectivity.insert(mesh.face_connectivity.end(), q.begin(), q.end());
    mesh.face_offsets.push_back(static_cast<MeshIndex>(mesh.face_connectivity.size()));
    mesh.face_tag.push_back(tag);
  }
}

// Welding leaves points no cell (nor facet left to the filler) uses: renumber the rest, keeping
// their order.
void remove_unused_points(VolumeMesh& mesh, std::vector<CavityFacet>& facets) {
  std::vector<bool> used(mesh.point_count(), false);  // a bit a point: the common case renumbers nothing
  for (const auto v : mesh.connectivity) used[static_cast<std::size_t>(v)] = true;
  for (const auto& f : facets)
    for (const auto v : f.polygon) used[static_cast<std::size_t>(v)] = true;
  if (std::find(used.begin(), used.end(), false) == used.end()) return;
  std::vector<std::int64_t> id(mesh.point_count(), -1);
  for (std::size_t v = 0; v < id.size(); ++v)
    if (used[v]) id[v] = 0;
  std::int64_t next = 0;
  for (std::size_t v = 0; v < id.size(); ++v) {
    if (id[v] < 0) continue;
    id[v] = next++;
    for (std::size_t d = 0; d < 3; ++d)  // in place: a point only moves down
      mesh.points[3 * static_cast<std::size_t>(id[v]) + d] = mesh.points[3 * v + d];
  }
  mesh.points.resize(3 * static_cast<std::size_t>(next));
  for (auto& v : mesh.connectivity) v = id[static_cast<std::size_t>(v)];
  for (auto& v : mesh.face_connectivity) v = id[static_cast<std::size_t>(v)];
  for (auto& f : facets)
    for (auto& v : f.polygon) v = id[static_cast<std::size_t>(v)];
}

}  // namespace

UnfilledMesh assemble_columns(const GridStack& grids, const AssemblySettings& settings, AssemblyReport& report) {
  if (grids.horizons.size() < 2) throw std::invalid_argument("assemblers.columns needs at least two horizons");
  for (const auto& g : grids.horizons)
    if (g.xyz.size() != grids.nodes_per_horizon())
      throw std::invalid_argument("assemblers.columns needs grids mapped to 3D (a mappers.* stage before it)");
  // Walls that move between horizons (placement per_horizon) are meshed in fault bands.
  const bool banded = fault_walls_move(grids);
  if (!banded) check_walls_agree(grids);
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
      if (cut && halved[q] && cut != halved[q] && banded) continue;  // only the bands meet it
      if (cut && halved[q] && cut != halved[q])
        throw std::invalid_argument("two faults cross quad (" + std::to_string(q % grids.ni) + "," +
                                    std::to_string(q / grids.ni) + "): crossing faults are not supported yet");
      if (cut) halved[q] = cut;
    }
  const FaultLips lips = banded ? fault_lips(grids, index) : FaultLips{};
  const FaultSurface faults = banded ? rebuild_faults(grids, lips, mesh) : FaultSurface{};
  const FaultBands bands = banded ? find_fault_bands(grids, lips, faults, mesh) : FaultBands{};
  // A cell none of whose corners is on a fault's edge, alone in its layer, is a plain hexahedron that no
  // later step touches: written at once, never held as a column cell (tens of millions of them).
  std::vector<std::uint8_t> on_fault(grids.nodes_per_horizon(), banded ? 1 : 0);
  for (const auto& g : grids.horizons)
    for (std::size_t q = 0; q < grids.nodes_per_horizon(); ++q)
      for (int e = 0; e < 4; ++e) {
        if (g.edge_fault[q][e] < 0) continue;
        const std::size_t east = q + 1, north = q + grids.ni;  // the ends of the GridEdges from q
        for (const std::size_t end : e == kEast       ? std::array{q, east}
                                     : e == kNorth    ? std::array{q, north}
                                     : e == kDiagonal ? std::array{q, north + 1}
                                                      : std::array{east, north})
          on_fault[end] = 1;
      }
  auto divided = [&](std::size_t k) { return k < grids.layer_cells.size() && grids.layer_cells[k].count > 1; };
  // Room for every cell and tagged face, and a few more for the cut cells (tens of millions of them are
  // not copied by doubling).
  const std::size_t quads = static_cast<std::size_t>(grids.ni - 1) * (grids.nj - 1);
  std::size_t expected = 0, faces = nh * quads;
  for (std::size_t k = 0; k + 1 < nh; ++k) {
    const std::size_t count = divided(k) ? static_cast<std::size_t>(grids.layer_cells[k].count) : 1;
    expected += count * quads;
    faces += count * 2 * (grids.ni + grids.nj);  // on the box sides
  }
  expected += expected / 50 + 1024;
  faces += faces / 50 + 1024;
  mesh.cell_types.reserve(expected);
  mesh.offsets.reserve(expected + 1);
  mesh.connectivity.reserve(8 * expected);
  for (std::vector<double>* a : column_arrays(mesh)) a->reserve(expected);
  mesh.face_offsets.reserve(faces + 1);
  mesh.face_tag.reserve(faces);
  mesh.face_connectivity.reserve(4 * faces);
  std::size_t plain = 0;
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
        if (banded && bands.contains(k, q)) continue;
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
          cell.layer = cell.k = static_cast<std::int32_t>(k);
          cell.top_tag = k == 0 ? 0 : -1;  // each horizon's faces once: the one below every layer
          cell.bottom_tag = static_cast<std::int32_t>(k + 1);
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
          if (cell.corners == 4 && !divided(k) &&
              std::none_of(cell.node.begin(), cell.node.end(), [&](std::size_t n) { return on_fault[n] != 0; })) {
            emit_hexahedron(cell, mesh);
            ++plain;
          } else {
            cells.push_back(cell);
          }
        }
      }
  }

  for (const auto& h : model.horizons) mesh.face_tag_names.push_back(h.name);
  for (const auto& f : model.faults) mesh.face_tag_names.push_back(f.name);
  for (const char* side : {"south", "east", "north", "west"}) mesh.face_tag_names.push_back(side);
  std::unordered_map<std::size_t, std::vector<std::int64_t>> pillars;
  if (!banded)
    for (const std::size_t n : index.split_nodes()) pillars[n] = index.pillar(n);
  // Crossing lips are welded within a fraction of the mean layer thickness.
  double z_top = 0, z_bottom = 0;
  for (const auto& p : grids.horizons.front().xyz) z_top += p[2] / static_cast<double>(grids.nodes_per_horizon());
  for (const auto& p : grids.horizons.back().xyz) z_bottom += p[2] / static_cast<double>(grids.nodes_per_horizon());
  const double layer = (z_top - z_bottom) / static_cast<double>(nh - 1);
  const WeldReport weld = weld_crossing_lips(cells, pillars, settings.weld_tolerance * layer, mesh);
  report.welded = weld.pairs;
  report.largest_weld = weld.largest_move;
  std::optional<SubLayerPoints> sublayers;
  if (std::any_of(grids.layer_cells.begin(), grids.layer_cells.end(),
                  [](const LayerCells& l) { return l.count > 1; })) {
    sublayers.emplace(grids.layer_cells, static_cast<std::int32_t>(nh - 1), mesh);
    const SnapReport merged =
        divide_layers(cells, *sublayers, pillars, settings.sublayer_weld_tolerance * layer, kSublayerSnap, mesh);
    report.welded += merged.merged;
    report.largest_weld = std::max(report.largest_weld, merged.largest_move);
  }
  BandSurface surface = banded
                            ? band_surface(grids, index, faults, bands, halved, sublayers ? &*sublayers : nullptr, mesh)
                            : BandSurface{};
  const ConformityReport conformity = emit_cells(cells, pillars, surface.split_faces, mesh);
  if (banded) add_band_pyramids(surface, sublayers ? &*sublayers : nullptr, mesh);
  remove_unused_points(mesh, surface.facets);
  report.cells = conformity.cells;
  report.cells.hexahedra += plain;
  report.cells.pyramids += surface.pyramids.size();
  report.split_cells = conformity.split_cells;
  report.fault_faces = conformity.fault_faces + surface.fault_triangles;
  report.lip_crossings = faults.crossings;
  report.cavity_facets = surface.facets.size();
  // Every cell checked, and its volume summed (the cavities' are the filler's).
  std::vector<std::string> horizon_names;  // so that a refusal names the layer's horizons
  for (const auto& h : model.horizons) horizon_names.push_back(h.name);
  const CellsChecked checked = check_cells(mesh, 0, horizon_names, settings.threads);
  report.min_scaled_jacobian = checked.min_scaled_jacobian;
  report.volume = checked.volume;
  UnfilledMesh out;
  out.mesh = std::make_shared<const VolumeMesh>(std::move(mesh));
  out.facets = std::move(surface.facets);
  return out;
}

}  // namespace basinmesh::assembly
