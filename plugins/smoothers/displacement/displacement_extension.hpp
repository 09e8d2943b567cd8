#pragma once
// A displacement given on part of a planar mesh (its moving boundary) extended into the rest by the
// elliptic system of seed 001 section 3.1: -Laplace(v) - lambda grad(div v) = 0, v given where fixed.
// P1 finite elements (the same on every triangle: exact for any linear v, whatever lambda); lambda > 0
// resists compression and dilation as an elastic body would, lambda = 0 moves each component harmonically.
#include <basinmesh/data/triangle_mesh_2d.hpp>

#include <cstdint>
#include <vector>

namespace basinmesh::smoothing {

struct DisplacementReport {
  std::size_t fixed = 0, free = 0;
  double min_area_ratio = 1;  // of the moved triangles' areas over their own before: <= 0 means turned over
  std::int64_t worst_triangle = -1;
};

// `displacement`: 2 values per point; `fixed`: per point, 1 where the displacement is given. Returns the
// displacement of every point (the fixed ones as given). Throws std::invalid_argument for sizes that do
// not match, or no fixed point in a connected part of the mesh (the system would be singular).
std::vector<double> extend_displacement(const TriangleMesh2D& mesh, const std::vector<double>& displacement,
                                        const std::vector<std::uint8_t>& fixed, double lambda,
                                        DisplacementReport& report);

}  // namespace basinmesh::smoothing
