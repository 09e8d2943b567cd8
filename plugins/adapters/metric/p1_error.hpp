#pragma once
// The L2 error of a P1 field on a triangle mesh against a function, measured as an independent
// reader would: the field minus the function at the nodes of a cells x cells grid of the square
// [lo, hi]^2 (each cell cut into two triangles along its rising diagonal), integrated exactly as a P1
// field on that grid. Grid nodes outside the mesh count as errors of the whole function value.
#include "expression.hpp"

#include <basinmesh/data/triangle_mesh_2d.hpp>

#include <vector>

namespace basinmesh::adaptation {

double p1_l2_error(const TriangleMesh2D& mesh, const std::vector<double>& values, const Expression& f, double lo,
                   double hi, int cells);

}  // namespace basinmesh::adaptation
