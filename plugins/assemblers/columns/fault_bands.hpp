#pragma once
// Faults whose walls move from horizon to horizon (matchers.nearest placement: per_horizon, the
// paper's). Between two horizons such a fault crosses columns, which hexahedra cannot follow: the
// quads it crosses in a layer, and those touching its lips on either horizon, are that layer's
// fault band. The bands are left out of the column cells and filled with tetrahedra
// (fillers.tetgen) inside a closed surface made of the horizon faces over the bands, pyramids on
// the faces of the column cells around them, the box sides, and the fault itself, rebuilt from its lips: every
// lip of every horizon, both sides, sorted down the fault and zipped pairwise into triangles, so
// that both sides and every layer meet the same fault triangles.
#include "column_points.hpp"
#include "fault_conformity.hpp"
#include "sublayers.hpp"

#include <basinmesh/data/unfilled_mesh.hpp>

#include <optional>
#include <set>

namespace basinmesh::assembly {

// One horizon's lip of one fault: its chain of grid nodes, ordered along the strike, and per
// node the copies on its left (0) and its right (1) side, the one before the node along the
// chain and the one after: two where another fault ends on this one there (a junction), else
// the same. point[side] is that side's chain of points: one per node, two at a junction.
// A fault that does not cut the horizon has an empty lip there.
struct Lip {
  std::vector<std::size_t> nodes;
  std::array<std::vector<std::array<std::uint8_t, 2>>, 2> copy;
  std::array<std::vector<std::int64_t>, 2> point;
};
using FaultLips = std::vector<std::vector<Lip>>;  // [fault][horizon]

// Every fault's lip on every horizon. Throws std::invalid_argument for walls that branch or
// run along the box side: not supported in bands yet.
FaultLips fault_lips(const GridStack& grids, const PointIndex& index);

struct FaultBands {
  std::vector<std::vector<std::uint8_t>> quads;  // per layer, per quad (indexed like its node (i,j)): 1 in a band
  [[nodiscard]] bool contains(std::size_t layer, std::size_t quad) const { return quads[layer][quad] != 0; }
};
struct FaultSurface;  // fault_surface.hpp
// The quads around every lip node, those the lips' chains sweep between two horizons in (i,j),
// and the column cells a rebuilt fault passes through in 3D.
FaultBands find_fault_bands(const GridStack& grids, const FaultLips& lips, const FaultSurface& faults,
                            const VolumeMesh& mesh);

// A pyramid on a column cell's quad face, its apex inside the band: the cell stays a
// hexahedron (or wedge) and the band's tetrahedra meet the pyramid's four triangles.
struct BandPyramid {
  std::array<std::int64_t, 5> nodes{};  // VTK order, positive volume
  std::int32_t layer = 0, block = -1;
};

struct BandSurface {
  std::vector<CavityFacet> facets;
  std::vector<BandPyramid> pyramids;
  std::set<FaceKey> split_faces;  // quad faces of column cells that meet the bands as two triangles
  std::vector<std::pair<std::array<std::int64_t, 4>, std::int32_t>> quad_faces;  // tagged faces the bands write
  std::size_t fault_triangles = 0;
};

// Its steps:
// - a quad only bands meet, cut along the diagonal (1: corners 0-2, 2: corners 1-3, counter-clockwise
//   from (i,j)) whose two triangles are the fuller in plan: the larger of their smaller areas;
std::uint8_t fuller_diagonal(const std::array<Vec3, 4>& corners);
// - the points of a fault's trace strictly between two of its points a and b, from a; none where
//   a and b are not on one trace.
std::optional<std::vector<std::int64_t>> trace_between(const FaultSurface& faults, std::int64_t a, std::int64_t b);

// halved: per quad, 1 where the column cells are cut along the diagonal, 2 the anti-diagonal.
// sublayers: the column cells' sub-layer points (null: one cell per layer); the faces the bands share with
// divided column cells are divided alike. Adds the pyramids' apexes to the mesh's points.
BandSurface band_surface(const GridStack& grids, const PointIndex& index, const FaultSurface& faults,
                         const FaultBands& bands, const std::vector<std::uint8_t>& halved, SubLayerPoints* sublayers,
                         VolumeMesh& mesh);

}  // namespace basinmesh::assembly
