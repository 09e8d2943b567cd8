#pragma once
// The corner-point grid as a VolumeMesh: one element per active cell, z up.
//
// * z = -depth (CoordinateSystem::z_was_depth); x, y interpolated on the pillars.
// * Orientation: the grid's handedness is checked once (the sign of its total volume); when i, j, k
//   are left-handed in (x, y, z up) every hexahedron lists its deeper face first, so a regular cell
//   always has positive volume in VTK's convention.
// * Corners that coincide exactly (pinch-outs: equal top and bottom depths on a pillar) make the
//   elements the cell really is, never a hexahedron with repeated nodes. Collapsed parallel edges:
//   2 side by side a wedge (exactly the trilinear cell); 1 two pyramids on the intact side faces;
//   2 diagonal ones two tetrahedra; 3 two tetrahedra on the diagonal through the intact edge (a
//   pyramid would flatten one of the warped faces that share three corners). Split top and bottom
//   faces always use the same diagonal, so the faces' warp cancels. Other coincidences: the
//   non-degenerate tetrahedra of the hexahedron's 6. Fully collapsed cells (a flat face or fewer than
//   4 distinct corners) are left out and counted.
// * Points are shared where corners coincide on the same pillar, so neighbours share nodes where the
//   grid is continuous and not across faults. Point array `pillar` names each point's pillar.
// * Cell arrays: i, j, k (0-based), actnum_index (i + NX*(j + NY*k)), volume (the element's own,
//   VTK-signed), cell_volume (the corner-point cell's exact trilinear volume, as Eclipse and OPM
//   compute it, oriented like volume; the same on each element of a split cell), cell_check (0 regular; 1 twisted: a
//   corner Jacobian of the wrong sign; 2 inverted: negative trilinear volume; kept as they are, counted) and every
//   per-cell keyword of the deck.
// * The FAULTS faces of active cells as tagged polygons (tag = the fault).
#include "grdecl_deck.hpp"

#include <basinmesh/data/volume_mesh.hpp>

#include <cstdint>
#include <string>

namespace basinmesh::grdecl {

struct MeshOptions {
  // Transform x, y with MAPAXES into map coordinates (left alone by default: crs.map_axes says how).
  bool apply_mapaxes = false;
};

struct MeshReport {
  std::int64_t cells = 0;      // NX*NY*NZ
  std::int64_t active = 0;     // ACTNUM
  std::int64_t collapsed = 0;  // active, zero volume: left out
  CellCounts elements;         // elements written
  std::int64_t split = 0;      // cells written as more than one element
  std::int64_t inverted = 0;   // negative trilinear volume (after orienting the grid)
  std::int64_t twisted = 0;    // positive volume, but a corner Jacobian of the wrong sign
  bool left_handed = false;    // i, j, k left-handed in (x, y, z up): nodes reordered
  bool mapaxes_applied = false;
  std::int64_t fault_faces = 0;  // tagged polygons
};

VolumeMesh build_volume_mesh(const Deck& deck, const MeshOptions& options = {}, MeshReport* report = nullptr);

// The coordinate system a deck declares: GRIDUNIT as the axis units ("m", "ft", "cm"; other words as
// written), z_was_depth, MAPAXES in map_axes, MAPUNITS in the name ("MAPUNITS METRES").
CoordinateSystem coordinate_system(const Deck& deck);

// MAPAXES applied to COORD: (x, y) -> origin + x * unit X axis + y * unit Y axis.
std::vector<double> map_coordinates(const Deck& deck);

// COORD as the mesh and the model are built from it: MAPAXES applied when asked for, present, and the
// grid not in map units already (GRIDUNIT ... MAP).
struct Pillars {
  Pillars(const Deck& deck, const MeshOptions& options);
  bool mapped = false;
  std::vector<double> coord;
};

}  // namespace basinmesh::grdecl
