#include <basinmesh/data/basin_model.hpp>
#include <basinmesh/data/grid_stack.hpp>
#include <basinmesh/data/polyline_set.hpp>
#include <basinmesh/data/quality_report.hpp>
#include <basinmesh/data/unfolded_model.hpp>
#include <basinmesh/data/volume_mesh.hpp>

#include <limits>
#include <stdexcept>

namespace basinmesh {

Data::~Data() = default;

std::string_view to_string(SurfaceRole role) {
  switch (role) {
    case SurfaceRole::horizon:
      return "horizon";
    case SurfaceRole::fault:
      return "fault";
    case SurfaceRole::boundary:
      return "boundary";
  }
  return "unknown";
}

Surface& BasinModel::horizon(std::int64_t index) {
  if (index < 0 || static_cast<std::size_t>(index) >= horizons.size())
    throw std::invalid_argument("horizon " + std::to_string(index) + " does not exist: the model has " +
                                std::to_string(horizons.size()) + " horizons");
  return horizons[static_cast<std::size_t>(index)];
}

std::vector<Surface>& BasinModel::surfaces(SurfaceRole role) {
  switch (role) {
    case SurfaceRole::horizon:
      return horizons;
    case SurfaceRole::fault:
      return faults;
    case SurfaceRole::boundary:
      break;
  }
  return boundaries;
}

const std::vector<Surface>& BasinModel::surfaces(SurfaceRole role) const {
  return const_cast<BasinModel*>(this)->surfaces(role);  // NOLINT: same lookup, const view
}

int node_count(CellType type) {
  switch (type) {
    case CellType::tetra:
      return 4;
    case CellType::hexahedron:
      return 8;
    case CellType::wedge:
      return 6;
    case CellType::pyramid:
      return 5;
  }
  return 0;
}

std::string_view to_string(CellType type) {
  switch (type) {
    case CellType::tetra:
      return "tetra";
    case CellType::hexahedron:
      return "hexahedron";
    case CellType::wedge:
      return "wedge";
    case CellType::pyramid:
      return "pyramid";
  }
  return "unknown";
}

void CellCounts::add(CellType type) {
  ++(type == CellType::tetra        ? tetrahedra
     : type == CellType::hexahedron ? hexahedra
     : type == CellType::wedge      ? wedges
                                    : pyramids);
}

std::string CellCounts::describe(std::string_view wedge_word) const {
  return std::to_string(hexahedra) + " hexahedra, " + std::to_string(wedges) + " " + std::string(wedge_word) + ", " +
         std::to_string(pyramids) + " pyramids, " + std::to_string(tetrahedra) + " tetrahedra";
}

CellCounts VolumeMesh::cell_counts() const {
  CellCounts counts;
  for (auto type : cell_types) counts.add(static_cast<CellType>(type));
  return counts;
}

void VolumeMesh::add_cell(CellType type, std::span<const std::int64_t> nodes) {
  if (static_cast<int>(nodes.size()) != node_count(type))
    throw std::invalid_argument("a " + std::string(to_string(type)) + " takes " + std::to_string(node_count(type)) +
                                " nodes, got " + std::to_string(nodes.size()));
  if (connectivity.size() + nodes.size() > static_cast<std::size_t>(std::numeric_limits<MeshIndex>::max()))
    throw std::length_error("a VolumeMesh holds at most 2^31 - 1 connectivity entries");
  cell_types.push_back(static_cast<std::uint8_t>(type));
  for (const std::int64_t id : nodes) connectivity.push_back(static_cast<MeshIndex>(id));
  offsets.push_back(static_cast<MeshIndex>(connectivity.size()));
}

const NamedArray* VolumeMesh::find_cell_data(std::string_view name) const {
  for (const auto& a : cell_data)
    if (a.name == name) return &a;
  return nullptr;
}

}  // namespace basinmesh
