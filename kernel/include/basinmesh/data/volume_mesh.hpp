#pragma once
// A mixed volume mesh in VTK's layout (points, cell types, offsets,
// connectivity) so a VTU writes without copying. Node order within a cell is
// VTK's: hexahedron 12, wedge 13, pyramid 14, tetra 10.
#include <basinmesh/data/data.hpp>
#include <basinmesh/data/geometry.hpp>

#include <span>
#include <string>

namespace basinmesh {

// Point ids and offsets into the connectivity: 32 bits, as VTK's 32-bit cell arrays, so that a mesh of
// tens of millions of cells fits in memory (up to 2^31 - 1 points and connectivity entries; the
// writers of VTK files widen nothing, the readers refuse larger files).
using MeshIndex = std::int32_t;

enum class CellType : std::uint8_t { tetra = 10, hexahedron = 12, wedge = 13, pyramid = 14 };

BASINMESH_API int node_count(CellType type);
BASINMESH_API std::string_view to_string(CellType type);

// Cells by type.
struct BASINMESH_API CellCounts {
  std::size_t tetrahedra = 0, hexahedra = 0, wedges = 0, pyramids = 0;

  void add(CellType type);
  [[nodiscard]] std::size_t total() const { return tetrahedra + hexahedra + wedges + pyramids; }
  // "12 hexahedra, 3 wedges, 0 pyramids, 4 tetrahedra"; `wedge_word` names the wedges ("prisms" in Gmsh).
  [[nodiscard]] std::string describe(std::string_view wedge_word = "wedges") const;
};

class BASINMESH_API VolumeMesh : public DataOf<VolumeMesh> {
 public:
  static constexpr std::string_view kTypeName = "basinmesh.VolumeMesh@1";

  CoordinateSystem crs;
  std::vector<double> points;            // x y z per point
  std::vector<std::uint8_t> cell_types;  // CellType values
  std::vector<MeshIndex> offsets{0};     // cell c's nodes: connectivity[offsets[c] .. offsets[c+1])
  std::vector<MeshIndex> connectivity;
  std::vector<NamedArray> point_data;
  std::vector<NamedArray> cell_data;  // layer, block, quality, ...
  // Tagged boundary and interior faces (horizons, faults, box sides) as polygons.
  std::vector<MeshIndex> face_offsets{0};
  std::vector<MeshIndex> face_connectivity;
  std::vector<std::int32_t> face_tag;  // index into face_tag_names
  std::vector<std::string> face_tag_names;

  [[nodiscard]] std::size_t point_count() const { return points.size() / 3; }
  [[nodiscard]] std::size_t cell_count() const { return cell_types.size(); }
  [[nodiscard]] CellCounts cell_counts() const;
  [[nodiscard]] Vec3 point(std::int64_t id) const {
    const auto o = static_cast<std::size_t>(id) * 3;
    return {points[o], points[o + 1], points[o + 2]};
  }
  void add_point(const Vec3& p) { points.insert(points.end(), p.begin(), p.end()); }
  // Appends a cell; nodes must number node_count(type).
  void add_cell(CellType type, std::initializer_list<std::int64_t> nodes) {
    add_cell(type, std::span<const std::int64_t>(nodes.begin(), nodes.size()));
  }
  void add_cell(CellType type, std::span<const std::int64_t> nodes);
  [[nodiscard]] const NamedArray* find_cell_data(std::string_view name) const;
};

}  // namespace basinmesh
