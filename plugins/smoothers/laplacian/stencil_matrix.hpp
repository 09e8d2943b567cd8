#pragma once
// A structured stencil's free rows as an Eigen sparse matrix over its unknowns (the free nodes, numbered
// in stencil order), for the sparse direct solvers that back up the multigrid.
#include "grid_stencil.hpp"

#include <Eigen/Sparse>

#include <vector>

namespace basinmesh::smoothing {

struct StencilMatrix {
  Eigen::SparseMatrix<double> a;
  std::vector<std::size_t> node;  // stencil index of every unknown
};

StencilMatrix stencil_matrix(const GridStencil& stencil);

// x on the free nodes: A x = b by Eigen's simplicial LDLT (A symmetric); false when A is not positive
// definite enough to factorise.
bool solve_ldlt(const GridStencil& stencil, const GridField& b, GridField& x);

}  // namespace basinmesh::smoothing
