#pragma once
// Volume meshes for the mesh-file tests (Gmsh, TetGen, VTK readers) and the
// mesh-writer benchmark, built here so that every expected count is known.
#include <basinmesh/data/volume_mesh.hpp>
#include <basinmesh/json_writer.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace basinmesh::test {

// One cell of each type, each pair sharing a face, in VTK node order and
// positive volume: hexahedron, wedge on its +x face, pyramid on its top,
// tetrahedron on a side of the pyramid; moved to UTM-sized coordinates (Float32
// would lose bits). Cell arrays layer (1 1 2 2), quality and centroid (3
// components); point arrays depth and displacement (3 components); faces: a
// quad tagged H1, a quad tagged F1, a triangle tagged boundary, an untagged
// triangle; a fourth tag name `unused` that no face carries.
VolumeMesh mixed_mesh();

// nx x ny x nz unit hexahedra (spacing 1, origin `origin_x`), cell array
// `layer` = k + 1, boundary quads tagged top, bottom and sides.
VolumeMesh hex_block(std::size_t nx, std::size_t ny, std::size_t nz, double origin_x = 0.0);

// Every hexahedron of a block cut into 6 positive tetrahedra around its
// 0-6 diagonal (conforming between neighbours); cell arrays copied to each
// piece, boundary quads cut into triangles along the same diagonals.
VolumeMesh tetrahedralize(const VolumeMesh& hexes);

// Signed volume of cell c (positive for VTK's orientation), by splitting it
// into tetrahedra around its first node.
double cell_volume(const VolumeMesh& mesh, std::size_t c);

// The mesh as JSON (points, cells, faces, tag names, arrays; numbers in
// shortest round-trip form) for the Python checks that read our files.
std::string to_json(const VolumeMesh& mesh);

// The members of to_json's object, written into the object `json` has open.
void write_mesh_fields(JsonWriter& json, const VolumeMesh& mesh);

// `"key": [values...]`, integers as integers.
template <class T>
void write_list(JsonWriter& json, std::string_view key, const std::vector<T>& values) {
  json.key(key).begin_array();
  for (const auto& v : values) {
    if constexpr (std::is_integral_v<T>)
      json.value(static_cast<std::int64_t>(v));
    else
      json.value(v);
  }
  json.end_array();
}

// `"key": [{"name", "components", "values"}...]`.
void write_arrays(JsonWriter& json, std::string_view key, const std::vector<NamedArray>& arrays);

// The main() of the sample writers that the Python checks run: with `min_args` to `max_args`
// arguments, runs `write` on them and returns 0; otherwise prints "usage: <program> <usage>" and
// returns 2; an exception is printed as "<program>: <what>" and gives 1.
int run_sample_writer(int argc, char** argv, const char* program, const char* usage, int min_args, int max_args,
                      const std::function<void(const std::vector<std::string>& args)>& write);

}  // namespace basinmesh::test
