#pragma once
// Tetrahedra inside a closed surface of facets, by TetGen: the facets go to a .poly in a private
// temporary folder, `tetgen -pYA` runs as a separate process (TetGen is AGPL and never linked)
// with a time limit, and its .node/.ele/.face come back. -Y keeps every facet as given (the
// neighbours' faces stay conforming), -A numbers the regions the facets enclose.
#include <basinmesh/data/unfilled_mesh.hpp>

#include <string>

namespace basinmesh::filling {

struct FillSettings {
  std::string tetgen = "tetgen";  // the executable (PATH is searched)
  double time_limit = 600;        // seconds
  double radius_edge = 0;         // TetGen's -q bound on the radius-edge ratio (0: no quality refinement)
};

struct FillResult {
  std::vector<double> new_points;    // points TetGen added, to append after the mesh's own
  std::vector<std::int64_t> tetra;   // 4 point ids per tetrahedron (mesh ids, then new points)
  std::vector<std::int32_t> region;  // per tetrahedron: TetGen's region number
  std::vector<std::int64_t> faces;   // 3 point ids per triangle that lies on a facet
  std::vector<std::int32_t> facet;   // per triangle: its facet
};

struct FillReport {
  std::size_t parts = 0;              // closed surfaces meshed side by side
  std::size_t parts_by_layer = 0;     // of those, meshed again layer by layer after TetGen failed on them
  std::size_t parts_tightened = 0;    // meshed whole with a tighter coplanarity tolerance after the default failed
  std::size_t parts_as_polygons = 0;  // meshed whole from the polygons as TetGen triangulates them, ours failing
};

// Each closed part of the surface by its own TetGen, its polygons given as our triangles; a part
// TetGen fails on, again with the polygons as TetGen triangulates them, with tighter coplanarity
// tolerances (-T1e-12, then -T1e-16), then layer by layer. Throws std::runtime_error when TetGen is
// missing, fails (its last message is quoted) or runs out of time; std::invalid_argument when its output does not keep
// the given points.
FillResult fill_with_tetgen(const VolumeMesh& mesh, const std::vector<CavityFacet>& facets,
                            const FillSettings& settings, FillReport& report);

}  // namespace basinmesh::filling
