#pragma once
// assemblers.columns: hexahedra between consecutive horizons, column by
// column; a quad a fault cuts along its diagonal gives two wedges. Each cell
// takes, at every corner, the node copy of its own side of the faults. Where
// the other side's lips meet a cell's fault pillar between its own horizons,
// the cell is cut into pyramids and tetrahedra (fault_conformity.hpp), so the
// mesh is conforming across faults.
#include <basinmesh/data/grid_stack.hpp>
#include <basinmesh/data/volume_mesh.hpp>

namespace basinmesh::assembly {

struct AssemblySettings {
  double weld_tolerance = 0.05;  // crossing lips welded within this fraction of the mean layer thickness
};

struct AssemblyReport {
  std::size_t hexahedra = 0, wedges = 0, pyramids = 0, tetrahedra = 0;
  std::size_t split_cells = 0;
  std::size_t welded = 0;   // lip copies welded where a fault's throw changes sign (near its tip)
  double largest_weld = 0;  // the largest move that welding made  // column cells cut into pyramids and tets to meet
                            // the other side of a fault
  double min_scaled_jacobian = 1;
  double volume = 0;
  std::size_t fault_faces = 0;  // cell faces on fault walls
};

// Throws std::invalid_argument, writing nothing, when the stack is not
// column-conforming (fault walls differ between horizons), when a layer
// pinches out, or when a cell would be inverted.
VolumeMesh assemble_columns(const GridStack& grids, const AssemblySettings& settings, AssemblyReport& report);

}  // namespace basinmesh::assembly
