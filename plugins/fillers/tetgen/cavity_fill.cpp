#include "cavity_fill.hpp"

#include "cell_overlap.hpp"

#include <basinmesh/data/cell_geometry.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <stdexcept>
#include <string>

namespace basinmesh::filling {
namespace {

// A region of the fill under no horizon, by where it is: its first tetrahedron's centre and the tagged
// facet nearest to it.
std::string orphan_message(const std::vector<CavityFacet>& facets, const VolumeMesh& mesh, const std::int64_t* tet) {
  Vec3 centre{0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) centre[d] += mesh.point(tet[k])[d] / 4;
  std::string nearest;
  double best = std::numeric_limits<double>::max();
  for (const CavityFacet& f : facets) {
    if (f.tag < 0 || static_cast<std::size_t>(f.tag) >= mesh.face_tag_names.size() || f.polygon.empty()) continue;
    Vec3 c{0, 0, 0};
    for (const auto v : f.polygon)
      for (int d = 0; d < 3; ++d) c[d] += mesh.point(v)[d] / static_cast<double>(f.polygon.size());
    const double d2 = (c[0] - centre[0]) * (c[0] - centre[0]) + (c[1] - centre[1]) * (c[1] - centre[1]) +
                      (c[2] - centre[2]) * (c[2] - centre[2]);
    if (d2 < best) {
      best = d2;
      nearest = mesh.face_tag_names[static_cast<std::size_t>(f.tag)];
    }
  }
  char at[96];
  std::snprintf(at, sizeof at, "(%.6g, %.6g, %.6g)", centre[0], centre[1], centre[2]);
  return std::string("a region of the fault bands' fill at ") + at + (nearest.empty() ? "" : ", beside " + nearest) +
         ", lies under no horizon (TetGen closed it off from every labelled region); nothing was written";
}

// The cavities' tetrahedra, each region labelled (layer, block) by the horizon facet above it, and
// the tagged faces the facets own. Returns how many tetrahedra; orphans: how many had no region.
std::size_t add_tetrahedra(const std::vector<CavityFacet>& facets, const FillSettings& settings, VolumeMesh& mesh,
                           std::size_t& orphans, FillReport& fill_report) {
  const FillResult fill = fill_with_tetgen(mesh, facets, settings, fill_report);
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
    if (facets[static_cast<std::size_t>(fill.facet[f])].horizon >= 0)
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
      const CavityFacet& facet = facets[it->second];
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
  auto add_face = [&](const std::int64_t* first, const std::int64_t* last, std::int32_t tag) {
    mesh.face_connectivity.insert(mesh.face_connectivity.end(), first, last);
    mesh.face_offsets.push_back(static_cast<MeshIndex>(mesh.face_connectivity.size()));
    mesh.face_tag.push_back(tag);
  };
  // The cells that fill a layer's bands span the layer's cells: each takes the layer's first k (the least
  // k of the assembler's cells in that layer).
  NamedArray* k_array = nullptr;
  for (auto& a : mesh.cell_data)
    if (a.name == "k") k_array = &a;
  std::map<double, double> first_k;
  if (k_array)
    for (std::size_t c = 0; c < k_array->values.size() && c < layer.size(); ++c) {
      const auto [it, fresh] = first_k.try_emplace(layer[c], k_array->values[c]);
      if (!fresh) it->second = std::min(it->second, k_array->values[c]);
    }
  for (std::size_t t = 0; t < tets; ++t) {
    if (of[t].first < 0) throw std::invalid_argument(orphan_message(facets, mesh, &fill.tetra[4 * t]));
    const auto* v = &fill.tetra[4 * t];
    mesh.add_cell(CellType::tetra, {v[0], v[1], v[2], v[3]});
    layer.push_back(of[t].first);
    block.push_back(of[t].second);
    if (k_array) {
      const auto it = first_k.find(of[t].first);
      k_array->values.push_back(it != first_k.end() ? it->second : of[t].first);
    }
  }
  for (std::size_t f = 0; f < fill.facet.size(); ++f) {
    const CavityFacet& facet = facets[static_cast<std::size_t>(fill.facet[f])];
    if (facet.emit && facet.tag >= 0) add_face(&fill.faces[3 * f], &fill.faces[3 * f] + 3, facet.tag);
  }
  return tets;
}

}  // namespace

VolumeMesh fill_cavities(const UnfilledMesh& in, const FillSettings& settings, CavityFillReport& report) {
  VolumeMesh mesh = *in.mesh;
  if (in.facets.empty()) return mesh;
  const std::size_t first = mesh.cell_count();
  report.tetrahedra = add_tetrahedra(in.facets, settings, mesh, report.orphans, report.parts);
  check_cells_do_not_overlap(mesh);  // where TetGen's fill meets the cells around it
  // Every cell's volume summed; the tetrahedra checked (the assembler checked its own cells).
  const CellsChecked checked = check_cells(mesh, first);
  report.min_scaled_jacobian = checked.min_scaled_jacobian;
  report.volume = checked.volume;
  return mesh;
}

}  // namespace basinmesh::filling
