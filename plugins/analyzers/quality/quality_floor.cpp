#include "quality_floor.hpp"

#include <basinmesh/data/cell_geometry.hpp>
#include <basinmesh/data/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>

namespace basinmesh::quality {
namespace {

using vec3::cross, vec3::dot, vec3::minus, vec3::norm;

using FaceKey = std::vector<std::int64_t>;  // sorted node ids

// The tagged faces by their sorted nodes: which surface a cell's face lies on.
std::map<FaceKey, std::int32_t> tagged_faces(const VolumeMesh& mesh) {
  std::map<FaceKey, std::int32_t> out;
  for (std::size_t f = 0; f + 1 < mesh.face_offsets.size(); ++f) {
    FaceKey key(mesh.face_connectivity.begin() + mesh.face_offsets[f],
                mesh.face_connectivity.begin() + mesh.face_offsets[f + 1]);
    std::sort(key.begin(), key.end());
    out.emplace(std::move(key), mesh.face_tag[f]);
  }
  return out;
}

std::string why(const VolumeMesh& mesh, std::size_t c, const std::map<FaceKey, std::int32_t>& tags) {
  const auto type = static_cast<CellType>(mesh.cell_types[c]);
  const auto* nodes = &mesh.connectivity[static_cast<std::size_t>(mesh.offsets[c])];
  const int n = node_count(type);
  double shortest = std::numeric_limits<double>::max(), longest = 0, flat = std::numeric_limits<double>::max();
  double thinnest = 180;  // the smallest corner angle of any face, degrees
  std::string surfaces;
  std::set<std::int32_t> seen;
  for (const auto& face : cell_faces(type)) {
    const std::size_t m = face.size();
    std::vector<Vec3> p;
    for (const int q : face) p.push_back(mesh.point(nodes[q]));
    Vec3 normal{0, 0, 0};
    for (std::size_t k = 0; k < m; ++k) {
      const Vec3 a = minus(p[(k + 1) % m], p[k]), b = minus(p[(k + m - 1) % m], p[k]);
      const double la = norm(a);
      shortest = std::min(shortest, la);
      longest = std::max(longest, la);
      const Vec3 x = cross(a, b);
      for (int d = 0; d < 3; ++d) normal[d] += x[d];
      const double angle = std::atan2(norm(x), dot(a, b)) * 180 / std::numbers::pi;
      thinnest = std::min(thinnest, angle);
    }
    // How far the cell reaches off this face's plane: a flat cell reaches little off every face.
    double reach = 0;
    if (norm(normal) > 0)
      for (int q = 0; q < n; ++q)
        reach = std::max(reach, std::abs(dot(minus(mesh.point(nodes[q]), p[0]), normal)) / norm(normal));
    flat = std::min(flat, reach);
    FaceKey key;
    for (const int q : face) key.push_back(nodes[q]);
    std::sort(key.begin(), key.end());
    if (const auto it = tags.find(key); it != tags.end() && seen.insert(it->second).second) {
      const auto t = static_cast<std::size_t>(it->second);
      const std::string name = t < mesh.face_tag_names.size() ? mesh.face_tag_names[t] : "#" + std::to_string(t);
      surfaces += (surfaces.empty() ? "" : ", ") + name;
    }
  }
  char shape[200];
  if (shortest < 0.1 * longest)
    std::snprintf(shape, sizeof shape, "two corners %.3g m apart against a %.3g m edge (a needle)", shortest, longest);
  else if (flat < 0.1 * longest)
    std::snprintf(shape, sizeof shape, "its corners within %.3g m of one plane against a %.3g m edge (flat)", flat,
                  longest);
  else
    std::snprintf(shape, sizeof shape, "sheared: edges %.3g to %.3g m, %.3g m thick", shortest, longest, flat);
  char corner[64];
  std::snprintf(corner, sizeof corner, "; its thinnest face corner %.2f deg", thinnest);
  std::string out = std::string(shape) + corner;
  if (!surfaces.empty()) out += "; faces on " + surfaces;
  return out;
}

// A pyramid's apex as Verdict sees it: the corner of each tetrahedron (b[i-1], b[i], b[i+1], apex) there,
// which the corner values of the base (basinmesh/data/cell_geometry.hpp) leave out.
double apex_scaled_jacobian(const VolumeMesh& mesh, std::size_t c) {
  const auto* nodes = &mesh.connectivity[static_cast<std::size_t>(mesh.offsets[c])];
  const Vec3 apex = mesh.point(nodes[4]);
  double worst = 1;
  for (int i = 0; i < 4; ++i) {
    const Vec3 a = minus(mesh.point(nodes[(i + 3) % 4]), apex), b = minus(mesh.point(nodes[(i + 1) % 4]), apex),
               d = minus(mesh.point(nodes[i]), apex);
    const double lengths = norm(a) * norm(b) * norm(d);
    worst = std::min(worst, lengths > 0 ? dot(cross(a, b), d) / lengths : 0.0);
  }
  return worst * std::numbers::sqrt2;
}

}  // namespace

double verdict_scaled_jacobian(CellType type, double corner_value) {
  switch (type) {
    case CellType::tetra:
    case CellType::pyramid:
      return corner_value * std::numbers::sqrt2;
    case CellType::wedge:
      return corner_value * 2 / std::numbers::sqrt3;
    case CellType::hexahedron:
      break;
  }
  return corner_value;
}

FloorReport cells_under_floor(const VolumeMesh& mesh, const std::vector<double>& scaled_jacobian, const Floor& floor,
                              std::size_t keep) {
  FloorReport out;
  std::vector<std::pair<double, std::size_t>> under;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto type = static_cast<CellType>(mesh.cell_types[c]);
    double sj = verdict_scaled_jacobian(type, scaled_jacobian[c]);
    if (type == CellType::pyramid) sj = std::min(sj, apex_scaled_jacobian(mesh, c));
    if (!(sj < floor.of(type))) continue;
    ++out.below;
    ++out.by_type[type];
    under.emplace_back(sj, c);
  }
  std::sort(under.begin(), under.end());
  under.resize(std::min(under.size(), keep));
  const auto tags = tagged_faces(mesh);
  for (const auto& [sj, c] : under) {
    FloorCell cell{c, static_cast<CellType>(mesh.cell_types[c]), sj, {0, 0, 0}, why(mesh, c, tags)};
    const int n = node_count(cell.type);
    for (int q = 0; q < n; ++q) {
      const Vec3 p = mesh.point(mesh.connectivity[static_cast<std::size_t>(mesh.offsets[c] + q)]);
      for (int d = 0; d < 3; ++d) cell.centre[d] += p[d] / n;
    }
    out.worst.push_back(std::move(cell));
  }
  return out;
}

std::string floor_message(const VolumeMesh& mesh, const FloorCell& cell, const Floor& floor) {
  std::string labels;
  for (const char* name : {"layer", "block", "k"})
    if (const NamedArray* a = mesh.find_cell_data(name); a && cell.cell < a->values.size()) {
      const double v = a->values[cell.cell] + (std::string(name) == "block" ? 0 : 1);  // layer and k from 1
      labels += (labels.empty() ? "" : ", ") + std::string(name) + " " + std::to_string(static_cast<long long>(v));
    }
  if (!labels.empty()) labels = " (" + labels + ")";
  char head[240];
  std::snprintf(head, sizeof head, "%s %zu%s at (%.6g, %.6g, %.6g): scaled Jacobian %.3g under the floor %.3g: ",
                std::string(to_string(cell.type)).c_str(), cell.cell, labels.c_str(), cell.centre[0], cell.centre[1],
                cell.centre[2], cell.scaled_jacobian, floor.of(cell.type));
  return head + cell.why;
}

}  // namespace basinmesh::quality
