#pragma once
// A planar polygon (a fault band's piece of a box side) cut into triangles before TetGen sees it:
// TetGen 1.5.0 hangs in its surface meshing on some of those long, thin polygons (modelA5 at
// 130 x 130 and 150 x 150) and leaves a flat tetrahedron on others whose border has collinear
// points (at 200 x 200).
#include <basinmesh/data/volume_mesh.hpp>

#include <array>
#include <vector>

namespace basinmesh::filling {

// Ear clipping in the polygon's plane, the ear with the largest smallest angle first; collinear
// border points stay corners of the triangles. The triangles keep the polygon's orientation.
// Throws std::invalid_argument where no ear is left: a polygon that crosses itself or has no area
// (not every polygon that crosses itself is caught; the bands' box-side pieces are simple).
std::vector<std::array<std::int64_t, 3>> triangulate_planar(const std::vector<std::int64_t>& polygon,
                                                            const VolumeMesh& mesh);

}  // namespace basinmesh::filling
