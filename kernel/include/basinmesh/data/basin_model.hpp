#pragma once
// A basin model as readers deliver it: horizons (top to bottom), faults and
// boundary surfaces, each a double-precision OpenMesh triangle mesh, z up.
#include <basinmesh/data/data.hpp>
#include <basinmesh/data/geometry.hpp>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

enum class SurfaceRole : std::uint8_t { horizon, fault, boundary };

BASINMESH_API std::string_view to_string(SurfaceRole role);

// What a border edge of a surface lies on: nothing (an interior edge), or the
// surface of a given role and index in BasinModel::surfaces(role).
struct BorderTag {
  static constexpr std::int32_t kNone = -1;
  SurfaceRole role = SurfaceRole::boundary;
  std::int32_t index = kNone;

  [[nodiscard]] bool tagged() const { return index != kNone; }
  friend bool operator==(const BorderTag&, const BorderTag&) = default;
};

// OpenMesh 9's TriMesh has no move constructor, so moving (or reallocating a
// vector of) Surfaces copies their meshes: build surfaces in place
// (emplace_back, then fill; reserve first). Moving a whole BasinModel is cheap.
struct Surface {
  std::string name;
  SurfaceRole role = SurfaceRole::horizon;
  std::string geological_type;  // as the source says it: top, fault, normal_fault, boundary, ...
  TriMesh mesh;
  // Per face: the part (GOCAD TFACE) or fault block (patch) it belongs to.
  std::vector<std::int32_t> face_part;
  // Per edge (OpenMesh edge index): what a border edge lies on; interior edges untagged.
  std::vector<BorderTag> edge_tag;
  // Per-vertex properties (GOCAD PROPERTIES, e.g. throw), one value set per vertex.
  std::vector<NamedArray> vertex_arrays;
};

class BASINMESH_API BasinModel : public DataOf<BasinModel> {
 public:
  static constexpr std::string_view kTypeName = "basinmesh.BasinModel@1";

  std::string name;
  CoordinateSystem crs;
  std::vector<Surface> horizons;  // ordered top to bottom
  std::vector<Surface> faults;
  std::vector<Surface> boundaries;

  [[nodiscard]] std::vector<Surface>& surfaces(SurfaceRole role);
  [[nodiscard]] const std::vector<Surface>& surfaces(SurfaceRole role) const;
  // Horizon `index` (top to bottom); std::invalid_argument "horizon I does not exist: the model has N
  // horizons" past the last, for the stages that take a horizon by its index.
  [[nodiscard]] Surface& horizon(std::int64_t index);
  [[nodiscard]] std::size_t surface_count() const { return horizons.size() + faults.size() + boundaries.size(); }
};

}  // namespace basinmesh
