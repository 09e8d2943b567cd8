#include "column_assembly.hpp"

#include "cell_overlap.hpp"
#include "column_points.hpp"
#include "fault_bands.hpp"
#include "fault_conformity.hpp"
#include "fault_surface.hpp"
#include "lip_welding.hpp"
#include "tetgen_fill.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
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

// The bands' tetrahedra, each region labelled (layer, block) by the horizon face above it, and
// the tagged faces the bands own. Returns how many tetrahedra; orphans: how many had no region;
// fill_report: how TetGen's failures on parts were got round.
std::size_t fill_bands(const BandSurface& surface, const FillSettings& settings, VolumeMesh& mesh, std::size_t& orphans,
                       FillReport& fill_report) {
  const FillResult fill = fill_with_tetgen(mesh, surface.facets, settings, fill_report);
  mesh.points.insert(mesh.points.end(), fill.new_points.begin(), fill.new_points.end());
  auto point = [&](std::int64_t id) {
    const auto o = static_cast<std::size_t>(id) * 3;
    return Vec3{mesh.points[o], mesh.points[o + 1], mesh.points[o + 2]};
  };
  using Key = std::array<std::int64_t, 3>;
  auto key = [](Key k) {
    std::sort(k.begin(), k.end());
    return k;
  };
  // TetGen's triangles on horizon facets with a band below (it may split facets inside the domain).
  std::map<Key, std::size_t> labelling;
  for (std::size_t f = 0; f < fill.facet.size(); ++f)
    if (surface.facets[static_cast<std::size_t>(fill.facet[f])].horizon >= 0)
      labelling.emplace(key({fill.faces[3 * f], fill.faces[3 * f + 1], fill.faces[3 * f + 2]}),
                        static_cast<std::size_t>(fill.facet[f]));
  const std::size_t tets = fill.tetra.size() / 4;
  std::map<std::int32_t, std::pair<std::int32_t, std::int32_t>> label;  // region -> (layer, block)
  constexpr std::array<std::array<int, 4>, 4> kFaces{{{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}}};
  for (std::size_t t = 0; t < tets; ++t)
    for (const auto& [a, b, c, opposite] : kFaces) {
      const auto* v = &fill.tetra[4 * t];
      const auto it = labelling.find(key({v[a], v[b], v[c]}));
      if (it == labelling.end()) continue;
      const BandFacet& facet = surface.facets[it->second];
      // Below the facet (its triangle counter-clockwise seen from above)?
      const Vec3 p0 = point(facet.polygon[0]), p1 = point(facet.polygon[1]), p2 = point(facet.polygon[2]);
      const Vec3 x = point(v[opposite]);
      const Vec3 e1{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]}, e2{p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
      const Vec3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      if ((x[0] - p0[0]) * n[0] + (x[1] - p0[1]) * n[1] + (x[2] - p0[2]) * n[2] >= 0) continue;
      const std::pair here{facet.horizon, facet.block};
      const auto [at, fresh] = label.emplace(fill.region[t], here);
      if (!fresh && at->second.first != here.first)
        throw std::invalid_argument("the fault bands' fill joins layers " + std::to_string(at->second.first + 1) +
                                    " and " + std::to_string(here.first + 1) +
                                    " in one region: a fault or horizon facet leaks; nothing was written");
    }
  // Slivers TetGen leaves in no region of their own (region 0, or a pocket under no horizon)
  // take the label of a neighbour across a face that is on no facet.
  std::vector<std::pair<std::int32_t, std::int32_t>> of(tets, {-1, -1});
  for (std::size_t t = 0; t < tets; ++t)
    if (const auto it = label.find(fill.region[t]); it != label.end() && fill.region[t] != 0) of[t] = it->second;
  orphans = 0;
  for (std::size_t t = 0; t < tets; ++t) orphans += of[t].first < 0 ? 1 : 0;
  if (orphans > 0) {
    std::set<Key> on_facet;
    for (std::size_t f = 0; f < fill.facet.size(); ++f)
      on_facet.insert(key({fill.faces[3 * f], fill.faces[3 * f + 1], fill.faces[3 * f + 2]}));
    std::map<Key, std::vector<std::size_t>> by_face;
    for (std::size_t t = 0; t < tets; ++t)
      for (const auto& [a, b, c, opposite] : kFaces) {
        const auto* v = &fill.tetra[4 * t];
        by_face[key({v[a], v[b], v[c]})].push_back(t);
      }
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t t = 0; t < tets; ++t) {
        const auto* v = &fill.tetra[4 * t];
        for (const auto& [a, b, c, opposite] : kFaces) {
          if (of[t].first >= 0) break;
          const Key k = key({v[a], v[b], v[c]});
          if (on_facet.count(k) != 0) continue;
          for (const std::size_t u : by_face[k])
            if (u != t && of[u].first >= 0) {
              of[t] = of[u];
              changed = true;
              break;
            }
        }
      }
    }
  }
  auto& layer = mesh.cell_data[0].values;
  auto& block = mesh.cell_data[1].values;
  for (const BandPyramid& p : surface.pyramids) {
    mesh.add_cell(CellType::pyramid, {p.nodes[0], p.nodes[1], p.nodes[2], p.nodes[3], p.nodes[4]});
    layer.push_back(p.layer);
    block.push_back(p.block);
  }
  auto add_face = [&](const std::int64_t* first, const std::int64_t* last, std::int32_t tag) {
    mesh.face_connectivity.insert(mesh.face_connectivity.end(), first, last);
    mesh.face_offsets.push_back(static_cast<std::int64_t>(mesh.face_connectivity.size()));
    mesh.face_tag.push_back(tag);
  };
  for (const auto& [q, tag] : surface.quad_faces) add_face(q.data(), q.data() + 4, tag);
  for (std::size_t t = 0; t < tets; ++t) {
    if (of[t].first < 0)
      throw std::invalid_argument("a region of the fault bands' fill lies under no horizon; nothing was written");
    const auto* v = &fill.tetra[4 * t];
    mesh.add_cell(CellType::tetra, {v[0], v[1], v[2], v[3]});
    layer.push_back(of[t].first);
    block.push_back(of[t].second);
  }
  for (std::size_t f = 0; f < fill.facet.size(); ++f) {
    const BandFacet& facet = surface.facets[static_cast<std::size_t>(fill.facet[f])];
    if (facet.emit && facet.tag >= 0) add_face(&fill.faces[3 * f], &fill.faces[3 * f] + 3, facet.tag);
  }
  return tets;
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
  const BandSurface surface = banded ? band_surface(grids, index, faults, bands, halved, mesh) : BandSurface{};
  const ConformityReport conformity = emit_cells(cells, pillars, surface.split_faces, mesh);
  if (banded) {
    FillReport fill;
    report.band_tetrahedra = fill_bands(surface, settings.fill, mesh, report.band_orphans, fill);
    report.band_parts_by_layer = fill.parts_by_layer;
    report.band_parts_tightened = fill.parts_tightened;
    report.band_parts_as_polygons = fill.parts_as_polygons;
  }
  remove_unused_points(mesh);
  report.hexahedra = conformity.hexahedra;
  report.wedges = conformity.wedges;
  report.pyramids = conformity.pyramids + surface.pyramids.size();
  report.tetrahedra = conformity.tetrahedra + report.band_tetrahedra;
  report.split_cells = conformity.split_cells;
  report.fault_faces = conformity.fault_faces + surface.fault_triangles;
  report.lip_crossings = faults.crossings;

  if (banded) check_cells_do_not_overlap(mesh);  // where TetGen's fill meets the bands' pyramids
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
