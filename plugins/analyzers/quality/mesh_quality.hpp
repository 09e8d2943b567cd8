#pragma once
// analyzers.quality: the numbers of docs/DESIGN.md §6 for volume meshes and grid
// stacks, per element and summarised (min, mean, P1, P5, fixed-bin histograms).
#include <basinmesh/data/grid_stack.hpp>
#include <basinmesh/data/quality_report.hpp>
#include <basinmesh/data/volume_mesh.hpp>

namespace basinmesh::quality {

// Per cell, for ParaView: the scaled Jacobian and the worst of the cell's faces (non-orthogonality,
// two-point flux error).
struct CellQuality {
  std::vector<double> scaled_jacobian, face_non_orthogonality, tpfa_flux_error;
};

// Volume mesh: cells by type, hex fractions by count and by volume, inverted
// cells, total volume, the scaled Jacobian per type and the cells under 0.2,
// 0.3 and 0.5, and per interior face its non-orthogonality (the angle between
// the line joining two cells' centres and their shared face's normal) and the
// two-point flux error of a linear pressure field (docs/DESIGN.md §6).
void measure_mesh(const VolumeMesh& mesh, QualityReport& report, CellQuality& per_cell);

// Grid stack: per quad of every horizon, orthogonality q = min over corners of
// 1 - |θ - 90°| / 90° and the largest corner-angle deviation in plan (xy);
// per column edge between consecutive horizons, its tilt from the vertical;
// per node and split copy, its distance to its own horizon's triangles.
void measure_grids(const GridStack& grids, QualityReport& report);

}  // namespace basinmesh::quality
