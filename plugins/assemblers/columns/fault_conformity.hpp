#pragma once
// Conformity across faults. The two sides of a fault meet on its pillars (the
// split nodes' vertical lines), each side with its own horizons' lips, offset
// by the throw. On a pillar, every side's points sorted by height give one
// sequence; a cell whose own vertical edge has foreign points strictly inside
// it is cut from one apex (cell_kernel.hpp): a pyramid on each intact quad face, and on each
// face with foreign points either quads between consecutive pillar points
// (a fault face: the same quads the other side makes) or a fan of triangles
// from the corner opposite the foreign points (a face shared with a
// neighbour, which cuts it the same way) with a tetrahedron each.
#include <basinmesh/data/volume_mesh.hpp>

#include <array>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>

namespace basinmesh::assembly {

// A cell between two horizons over a quad or triangle of the grid, counter-clockwise in plan.
struct ColumnCell {
  std::int32_t layer = 0;  // stratigraphic
  std::int32_t k = 0;      // the cell's layer of cells, from the top (layer, where each layer is one cell)
  std::int32_t block = -1;
  std::int32_t top_tag = -1, bottom_tag = -1;  // the face tags of its top and bottom (horizons), or -1
  int corners = 4;
  std::array<std::size_t, 4> node{};         // grid node of each corner
  std::array<std::int64_t, 4> up{}, down{};  // point ids on the upper and the lower horizon
  std::array<std::int16_t, 4> side_fault{};  // side e = corners e -> e+1: the fault it lies on, or -1
  std::array<std::int32_t, 4> side_tag{};    // its face tag, or -1
};

struct ConformityReport {
  CellCounts cells;
  std::size_t split_cells = 0;
  std::size_t fault_faces = 0;
};

// A lip across a fault wall: point ids at the wall's smaller and at its larger grid node.
using Rung = std::pair<std::int64_t, std::int64_t>;
using WallKey = std::pair<std::size_t, std::size_t>;  // the wall's two grid nodes, smaller first

// Every fault wall's rungs: the top and bottom edges of the cells beside it, each once.
std::map<WallKey, std::vector<Rung>> wall_rungs(const std::vector<ColumnCell>& cells);

// A wall's rungs sorted from the top down by the heights z gives their points. Throws
// std::invalid_argument where two rungs cross between the wall's nodes (the throw changes by more
// than a layer there).
void sort_rungs(std::vector<Rung>& list, const std::function<double(std::int64_t)>& z);

// A fault face's piece between two pillars, its points on the left and on the right pillar, as
// triangles listed outward: the strip zipped from the top down, the higher next point first
// (`higher` orders the points, ties broken alike on both sides of the wall), so the cells on
// both sides cut it alike.
std::vector<std::array<std::int64_t, 3>> zip_pillars(std::vector<std::int64_t> left, std::vector<std::int64_t> right,
                                                     const std::function<bool(std::int64_t, std::int64_t)>& higher);

using FaceKey = std::array<std::int64_t, 4>;  // a quad's point ids, sorted
[[nodiscard]] FaceKey face_key(std::array<std::int64_t, 4> q);
// The two triangles of quad (a,b,c,d) that both cells sharing it use: the diagonal through its
// smallest point id, orientation kept.
[[nodiscard]] std::array<std::array<std::int64_t, 3>, 2> split_quad(const std::array<std::int64_t, 4>& q);

// The mesh's first three cell arrays, layer, block and k, made when the mesh has none.
std::array<std::vector<double>*, 3> column_arrays(VolumeMesh& mesh);

// A four-corner column cell kept whole: its hexahedron and its tagged faces (bottom, top, sides) appended,
// the cell arrays continued. The assembler writes the cells no fault touches with it at once; emit_cells,
// the ones nothing cuts.
void emit_hexahedron(const ColumnCell& cell, VolumeMesh& mesh);

// Appends every cell to the mesh (continuing the cell arrays layer, block and k) and the
// tagged faces (each cell's top_tag and bottom_tag, sides).
// pillars: for each split grid node, every point id of its copies.
// split_faces: quad faces that meet two triangles (fault bands); a cell with one is cut from its
// centre, into two tetrahedra on each such face and a pyramid on every other quad face.
// Throws std::invalid_argument where the lips of the two sides cross between pillars.
ConformityReport emit_cells(const std::vector<ColumnCell>& cells,
                            const std::unordered_map<std::size_t, std::vector<std::int64_t>>& pillars,
                            const std::set<FaceKey>& split_faces, VolumeMesh& mesh);

}  // namespace basinmesh::assembly
