#pragma once
// The Hessian of a P1 field at each vertex of a triangle mesh, recovered by a least-squares fit of a
// quadratic through the vertex's value and its neighbours' (the ring, or the two rings when the ring has
// fewer than six points, as at a corner): exact for a quadratic field on any mesh.
#include <basinmesh/data/triangle_mesh_2d.hpp>

#include <array>
#include <vector>

namespace basinmesh::adaptation {

// Per point: hxx, hxy, hyy.
std::vector<std::array<double, 3>> recover_hessians(const TriangleMesh2D& mesh, const std::vector<double>& values);

}  // namespace basinmesh::adaptation
