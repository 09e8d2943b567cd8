#pragma once
// Corner Jacobians and volumes of the standard cells, in VTK node order: the
// one definition every stage that checks or reports cells uses.
//
// Scaled Jacobian at a corner: det(e1, e2, e3) / (|e1| |e2| |e3|) with the
// corner's three edges in the order that makes a right-handed cell positive;
// the cell's value is the minimum over its corners (hexahedron 8, wedge 6,
// tetrahedron 4, pyramid: the 4 base corners with their apex edge). 1 for a
// unit cube and for a right prism's right-angled corners, <= 0 when inverted.
// No per-type normalisation (Verdict scales tets and wedges so the equilateral
// cell scores 1); this is the sign-exact, comparable-across-runs form.
#include <basinmesh/data/volume_mesh.hpp>

#include <array>
#include <span>
#include <string>
#include <vector>

namespace basinmesh {

BASINMESH_API double scaled_jacobian(CellType type, std::span<const Vec3> corners);

// Volume of the cell with bilinear quad faces (the trilinear hexahedron, the
// bilinear-sided wedge), exact by Gauss quadrature of det J.
BASINMESH_API double cell_volume(CellType type, std::span<const Vec3> corners);

// Orthogonality of a quad (docs/DESIGN.md §6; Yahiaoui et al., §2.1, in docs/REFERENCES.md): min over
// its corners of 1 - |theta - 90deg| / 90deg, theta the 3D angle at the corner; 1 for a rectangle.
BASINMESH_API double quad_orthogonality(const std::array<Vec3, 4>& corners);

// Every cell's volume summed, and the cells from `first` on checked: a positive scaled Jacobian,
// else std::invalid_argument "layer L: a T would be inverted (scaled Jacobian s) at (x, y, z);
// nothing was written", L from the mesh's first cell array (the layer). Given the horizons' names (top
// to bottom), the message starts "between horizons A and B, " (those of layer L). On `threads` threads,
// the same result (the first inverted cell's message, the volume to the bit) whatever their number.
struct CellsChecked {
  double min_scaled_jacobian = 1;  // of the cells checked
  double volume = 0;               // of every cell
};
BASINMESH_API CellsChecked check_cells(const VolumeMesh& mesh, std::size_t first = 0,
                                       const std::vector<std::string>& horizons = {}, int threads = 1);

// The faces of a cell type as corner indices in VTK order, each counter-clockwise seen from
// outside the cell.
BASINMESH_API const std::vector<std::vector<int>>& cell_faces(CellType type);

}  // namespace basinmesh
