#pragma once
// assemblers.columns: hexahedra between consecutive horizons, column by
// column; a quad a fault cuts along its diagonal gives two wedges. Each cell
// takes, at every corner, the node copy of its own side of the faults. Where
// the other side's lips meet a cell's fault pillar between its own horizons,
// the cell is cut into pyramids and tetrahedra (fault_conformity.hpp), so the
// mesh is conforming across faults. Where the walls move between horizons the
// columns a fault crosses are filled by TetGen instead (fault_bands.hpp).
#include <basinmesh/data/grid_stack.hpp>
#include <basinmesh/data/unfilled_mesh.hpp>

namespace basinmesh::assembly {

struct AssemblySettings {
  double weld_tolerance = 0.05;           // crossing lips welded within this fraction of the mean layer thickness
  double sublayer_weld_tolerance = 0.25;  // crossing sub-layers: a fraction of the mean sub-layer thickness
  int threads = 1;                        // for checking the cells
};

struct AssemblyReport {
  CellCounts cells;
  std::size_t split_cells = 0;    // column cells cut into pyramids and tets to meet the other side of a fault
  std::size_t cavity_facets = 0;  // around the fault bands, left to a filler (fillers.tetgen)
  std::size_t lip_crossings = 0;  // where a lip crosses one of the fault's other side in the bands
  std::size_t welded = 0;         // lip copies welded where a fault's throw changes sign (near its tip)
  double largest_weld = 0;        // the largest move that welding made
  double min_scaled_jacobian = 1;
  double volume = 0;
  std::size_t fault_faces = 0;  // cell faces on fault walls
};

// Walls that differ between horizons are meshed in fault bands (fault_bands.hpp): their cells
// around, their pyramids, and the facets of the cavities inside them, left to a filler.
// Throws std::invalid_argument, writing nothing, when two faults share a grid edge, when a layer
// pinches out, when a cell would be inverted, or when the bands cannot be built.
UnfilledMesh assemble_columns(const GridStack& grids, const AssemblySettings& settings, AssemblyReport& report);

}  // namespace basinmesh::assembly
