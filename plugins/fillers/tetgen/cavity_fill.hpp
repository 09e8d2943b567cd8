#pragma once
// fillers.tetgen: an assembler's cavities filled with TetGen's tetrahedra (tetgen_fill.hpp), each
// tetrahedron labelled (layer, block) by the horizon facet above it, the tagged faces the facets
// own written, and the result checked: no tetrahedron inverted, none overlapping a cell beside it.
#include "tetgen_fill.hpp"

#include <basinmesh/data/unfilled_mesh.hpp>

namespace basinmesh::filling {

struct CavityFillReport {
  std::size_t tetrahedra = 0;
  std::size_t orphans = 0;         // slivers in no region of their own, labelled by a neighbour
  FillReport parts;                // how TetGen's failures on parts were got round
  double min_scaled_jacobian = 1;  // of the tetrahedra
  double volume = 0;               // of the whole mesh
};

// Throws std::invalid_argument, std::runtime_error (TetGen missing, failing or out of time), as
// fill_with_tetgen; std::invalid_argument when a region lies under no horizon, a tetrahedron would
// be inverted, or cells overlap. Without facets, the mesh as it is.
VolumeMesh fill_cavities(const UnfilledMesh& in, const FillSettings& settings, CavityFillReport& report);

}  // namespace basinmesh::filling
