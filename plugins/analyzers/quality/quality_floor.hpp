#pragma once
// The cells under a quality floor (docs/DESIGN.md §6): which, where, and why. The floor is on the
// scaled Jacobian in Verdict's convention, each type scaled so that its regular cell scores 1 (a
// tetrahedron's corner value times √2, a wedge's times 2/√3, a pyramid's times √2, and a pyramid's apex
// taken as the corner of the four tetrahedra that meet there, as Verdict does).
#include <basinmesh/data/volume_mesh.hpp>

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace basinmesh::quality {

struct Floor {
  double cell = 0.05;       // every cell
  double hexahedron = 0.3;  // hexahedra
  // The floor a cell of this type must stay above: a hexahedron has both.
  [[nodiscard]] double of(CellType type) const {
    return type == CellType::hexahedron ? std::max(cell, hexahedron) : cell;
  }
};

// Our sign-exact corner value (basinmesh/data/cell_geometry.hpp) in Verdict's scale.
double verdict_scaled_jacobian(CellType type, double corner_value);

struct FloorCell {
  std::size_t cell = 0;
  CellType type = CellType::hexahedron;
  double scaled_jacobian = 0;  // Verdict's scale
  Vec3 centre{};
  std::string why;  // its shape, and the surfaces its faces lie on
};

struct FloorReport {
  std::size_t below = 0;
  std::map<CellType, std::size_t> by_type;
  std::vector<FloorCell> worst;  // the lowest first, at most `keep`
};

// The cells whose scaled Jacobian (corner values per cell, as measure_mesh gives them) falls under the floor.
FloorReport cells_under_floor(const VolumeMesh& mesh, const std::vector<double>& scaled_jacobian, const Floor& floor,
                              std::size_t keep);

// "tetra 123 (layer 2, block 1, k 5) at (x, y, z): scaled Jacobian 0.012 under the floor 0.05: why".
std::string floor_message(const VolumeMesh& mesh, const FloorCell& cell, const Floor& floor);

}  // namespace basinmesh::quality
