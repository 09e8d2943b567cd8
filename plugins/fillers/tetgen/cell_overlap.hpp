#pragma once
// Two cells that share a face must lie on its two sides, each going round it the other way. Two
// that go round it the same way overlap, which no corner Jacobian shows: a fault band's pyramid
// on the wrong side of its face, with TetGen's tetrahedra filling the same room.
#include <basinmesh/data/volume_mesh.hpp>

namespace basinmesh::filling {

// Throws std::invalid_argument naming the two cells' types and a corner of the face.
void check_cells_do_not_overlap(const VolumeMesh& mesh);

}  // namespace basinmesh::filling
