#pragma once
// One horizon's Dirichlet Laplace problem in plan, as the structured 9-point stencil of its grid:
// free nodes get the weighted mean of their neighbours (weights from the 3D reference
// triangulation), fixed nodes (border, fault paths and their neighbours, rigid nodes) are
// identity rows and their plan positions, seen from each free neighbour's side of any fault,
// go into the right-hand side. Every solver starts from this, so they all solve the same system.
#include "grid_stencil.hpp"
#include "laplacian_smoothing.hpp"

namespace basinmesh::smoothing {

struct HorizonSystem {
  GridStencil stencil;    // free rows: sum of the weights on the centre, -w to free neighbours
  GridField rhs;          // free rows: sum of w p over the fixed neighbours; fixed rows: their position
  GridField start;        // the plan positions now
  bool symmetric = true;  // false for mean-value weights
  std::size_t unknowns = 0;
  std::size_t negative_weights = 0;  // cotangent weights below 0 (before clamping)
};

HorizonSystem horizon_system(const GridStack& grids, const HorizonGrid& g, const SmoothSettings& settings);

// The plan position of every node (fixed ones unchanged), by settings.solver; report.iterations
// and report.residual (relative, ||rhs - A x|| / ||rhs|| over the free nodes) are updated.
GridField solve_system(const HorizonSystem& system, const SmoothSettings& settings, SmoothReport& report);

}  // namespace basinmesh::smoothing
