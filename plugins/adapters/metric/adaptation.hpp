#pragma once
// Mesh adaptation to functions (seed 001 section 2.2): on each pass the functions are sampled at the
// points, their Hessians recovered, the seed's metric made of each and intersected, and the domain
// remeshed in it; the next pass starts from that mesh.
#include "metric.hpp"
#include "metric_remesh.hpp"

#include <basinmesh/data/triangle_mesh_2d.hpp>

#include <functional>
#include <string>
#include <vector>

namespace basinmesh::adaptation {

enum class Intersection : std::uint8_t { reduction, seed_rule };

struct AdaptSettings {
  std::vector<std::string> functions;  // of x and y, as Expression reads them
  MetricBounds bounds;
  int passes = 4;
  Intersection intersection = Intersection::reduction;
};

struct AdaptPass {
  std::size_t points = 0, triangles = 0;
  RemeshReport remesh;
};

// The adapted mesh, with a point array per function (`f`, or `f1`, `f2`, ... for several), and one
// record per pass. Throws std::invalid_argument for an expression it cannot read or a start mesh
// without triangles or without boundary segments.
TriangleMesh2D adapt(const TriangleMesh2D& start, const AdaptSettings& settings, std::vector<AdaptPass>& passes);

// The same for fields given as functions (a surface's height, say) instead of settings.functions.
using Field = std::function<double(double, double)>;
TriangleMesh2D adapt(const TriangleMesh2D& start, const std::vector<Field>& fields, const AdaptSettings& settings,
                     std::vector<AdaptPass>& passes);

}  // namespace basinmesh::adaptation
