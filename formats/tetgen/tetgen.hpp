#pragma once
// TetGen's file formats (TetGen 1.5 manual, section 5): a tetrahedral mesh as
// .node/.ele/.face, and a closed surface as the .poly/.smesh input of
// `tetgen -p`. TetGen itself is AGPL and never linked: these are plain files
// that the `tetgen` executable reads and writes. formats/tetgen/README.md
// describes what goes where.
#include <basinmesh/data/geometry.hpp>
#include <basinmesh/data/volume_mesh.hpp>
#include <basinmesh/stage_descriptor.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace basinmesh {

// "mesh.ele", "mesh.node", "mesh.face" -> "mesh"; any other name is the stem itself.
[[nodiscard]] std::filesystem::path tetgen_stem(const std::filesystem::path& path);
// stem + ".node" (appended, so "cube.1" gives "cube.1.node").
[[nodiscard]] std::filesystem::path tetgen_file(const std::filesystem::path& stem, std::string_view extension);

// ------------------------------------------------------------------------------------------ .node/.ele/.face
struct TetgenWriteOptions {
  bool tets_only = false;  // write the tetrahedra and the triangular faces, skip the rest (else: an error)
};

struct TetgenWriteSummary {
  std::size_t tetrahedra = 0, skipped_cells = 0, faces = 0, skipped_faces = 0;
  std::uint64_t bytes = 0;
  std::vector<std::filesystem::path> files;  // .node, .ele, .face as written
};

// Writes stem.node (points, point arrays as attributes), stem.ele (tetrahedra,
// cell arrays as attributes) and stem.face (triangular tagged faces, boundary
// marker = face_tag + 1, 0 untagged), 1-based. Array and tag names go in
// `# basinmesh ...` comment lines that TetGen skips. A mesh with another cell
// type, or a quadrangle face, throws std::invalid_argument unless tets_only.
// Each file goes to a temporary first; none is left behind on failure.
TetgenWriteSummary write_tetgen(const VolumeMesh& mesh, const std::filesystem::path& path,
                                const TetgenWriteOptions& options = {});

// The three files parsed one by one (name is only for messages). Indices in
// .ele/.face count from the first index of the .node file (0 or 1, TetGen's rule).
struct TetgenNodes {
  std::vector<double> points;
  std::int64_t first_index = 1;
  std::vector<NamedArray> point_data;  // attributes, then `boundary_marker`
};
TetgenNodes parse_tetgen_nodes(std::string_view text, const std::filesystem::path& name);

struct TetgenElements {
  std::vector<MeshIndex> connectivity;  // 4 point indices per tetrahedron
  std::vector<NamedArray> cell_data;    // attributes (the first is TetGen's region attribute)
};
TetgenElements parse_tetgen_elements(std::string_view text, const std::filesystem::path& name,
                                     const TetgenNodes& nodes);

struct TetgenFaces {
  std::vector<MeshIndex> connectivity;  // 3 point indices per face
  std::vector<std::int64_t> marker;     // per face: its boundary marker as written (0: none)
  std::vector<std::int32_t> tag;        // index into names, -1 for marker 0 (or no marker)
  std::vector<std::string> names;       // from `# basinmesh face tag` lines, else marker_<m>
};
TetgenFaces parse_tetgen_faces(std::string_view text, const std::filesystem::path& name, const TetgenNodes& nodes);

// stem.node + stem.ele (+ stem.face when present and `faces`) -> VolumeMesh of tetrahedra.
VolumeMesh read_tetgen(const std::filesystem::path& path, bool faces = true);

Identification identify_tetgen(const std::filesystem::path& path, std::string_view head);

// ------------------------------------------------------------------------------------------ .poly/.smesh
struct TetgenRegion {
  Vec3 point{};            // a point inside the region
  double attribute = 0;    // TetGen's region attribute (-A)
  double max_volume = -1;  // TetGen's region volume constraint (-a), -1 for none
};

struct TetgenPlcOptions {
  bool split_quads = false;    // a quadrangle enters as two triangles cut along its 0-2 diagonal
  bool number_facets = false;  // marker = face index + 1 (tags ignored): which face an output triangle lies on
  std::vector<Vec3> holes;     // a point inside each volume hole
  std::vector<TetgenRegion> regions;
};

struct TetgenPlcSummary {
  std::size_t points = 0, facets = 0;
  std::uint64_t bytes = 0;
};

// The points the faces use, in ascending mesh index: point i of the PLC is mesh point plc_points()[i].
[[nodiscard]] std::vector<std::int64_t> plc_points(const VolumeMesh& surface);

// The tagged faces of `surface` (its cells are ignored) as a TetGen PLC: a
// .poly or .smesh by the extension of `path`, 1-based, one facet per face with
// boundary marker face_tag + 1. Throws std::invalid_argument on an empty or
// inconsistent surface; I/O errors as std::runtime_error, leaving no file.
TetgenPlcSummary write_tetgen_plc(const VolumeMesh& surface, const std::filesystem::path& path,
                                  const TetgenPlcOptions& options = {});

}  // namespace basinmesh
