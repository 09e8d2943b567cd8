#include "mesh_check.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>
#include <string>

namespace basinmesh {
namespace {

[[noreturn]] void invalid(const std::string& message) { throw std::invalid_argument("VolumeMesh: " + message); }

std::string str(std::size_t n) { return std::to_string(n); }

void check_offsets(const std::vector<MeshIndex>& offsets, std::size_t count, std::size_t connectivity,
                   const std::string& what) {
  if (offsets.size() != count + 1)
    invalid(what + " offsets have " + str(offsets.size()) + " values for " + str(count) + " entries");
  if (offsets.front() != 0) invalid(what + " offsets do not start at 0");
  if (!std::is_sorted(offsets.begin(), offsets.end())) invalid(what + " offsets decrease");
  if (static_cast<std::size_t>(offsets.back()) != connectivity)
    invalid(what + " offsets end at " + std::to_string(offsets.back()) + ", connectivity has " + str(connectivity) +
            " values");
}

void check_nodes(const std::vector<MeshIndex>& nodes, std::size_t points, const std::string& what) {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i] < 0 || static_cast<std::size_t>(nodes[i]) >= points)
      invalid(what + " connectivity[" + str(i) + "] = " + std::to_string(nodes[i]) + " is not one of the " +
              str(points) + " points");
}

void check_arrays(const std::vector<NamedArray>& arrays, std::size_t count, const std::string& what) {
  std::set<std::string_view> names;
  for (const auto& a : arrays) {
    if (a.name.empty()) invalid(what + ": an array has no name");
    if (!names.insert(a.name).second) invalid(what + ": two arrays are named '" + a.name + "'");
    if (a.components < 1)
      invalid(what + ": array '" + a.name + "' has " + std::to_string(a.components) + " components");
    if (a.values.size() != count * static_cast<std::size_t>(a.components))
      invalid(what + ": array '" + a.name + "' has " + str(a.values.size()) + " values, expected " + str(count) +
              " x " + std::to_string(a.components));
  }
}

}  // namespace

void check_volume_mesh(const VolumeMesh& mesh) {
  if (mesh.points.size() % 3 != 0) invalid(str(mesh.points.size()) + " coordinates is not x y z per point");
  if (mesh.offsets.empty()) invalid("cell offsets are empty (they start with 0)");
  check_offsets(mesh.offsets, mesh.cell_count(), mesh.connectivity.size(), "cell");
  for (std::size_t c = 0; c < mesh.cell_count(); ++c) {
    const auto type = static_cast<CellType>(mesh.cell_types[c]);
    const int nodes = node_count(type);
    if (nodes == 0) invalid("cell " + str(c) + " has the unknown type " + std::to_string(mesh.cell_types[c]));
    if (mesh.offsets[c + 1] - mesh.offsets[c] != nodes)
      invalid("cell " + str(c) + " (" + std::string(to_string(type)) + ") has " +
              std::to_string(mesh.offsets[c + 1] - mesh.offsets[c]) + " nodes");
  }
  check_nodes(mesh.connectivity, mesh.point_count(), "cell");
  check_arrays(mesh.point_data, mesh.point_count(), "point data");
  check_arrays(mesh.cell_data, mesh.cell_count(), "cell data");
  if (mesh.face_offsets.empty()) invalid("face offsets are empty (they start with 0)");
  const std::size_t faces = face_count(mesh);
  check_offsets(mesh.face_offsets, faces, mesh.face_connectivity.size(), "face");
  for (std::size_t f = 0; f < faces; ++f)
    if (mesh.face_offsets[f + 1] - mesh.face_offsets[f] < 3) invalid("face " + str(f) + " has fewer than 3 nodes");
  check_nodes(mesh.face_connectivity, mesh.point_count(), "face");
  if (mesh.face_tag.size() != faces) invalid(str(mesh.face_tag.size()) + " face tags for " + str(faces) + " faces");
  for (std::size_t f = 0; f < faces; ++f)
    if (mesh.face_tag[f] < -1 || mesh.face_tag[f] >= static_cast<std::int64_t>(mesh.face_tag_names.size()))
      invalid("face " + str(f) + " has the tag " + std::to_string(mesh.face_tag[f]) + ", but there are " +
              str(mesh.face_tag_names.size()) + " face tag names");
}

}  // namespace basinmesh
