#pragma once
// The kernel of a cell cut from one apex: the points that see every face of the cell from
// inside, i.e. that lie on the inner side of every plane its pieces' corners define. The
// kernel is convex, so the point deepest inside it (farthest from the nearest plane) is one
// well-defined apex, even where the cell's centre lies outside (a column sheared along a
// dipping fault).
#include <basinmesh/data/volume_mesh.hpp>

#include <array>
#include <vector>

namespace basinmesh::assembly {

// The half-space normal . x > offset, normal of unit length.
struct HalfSpace {
  Vec3 normal;
  double offset;
};

// The half-space on the side the corner's right-handed edges (to b, then to c) point into.
[[nodiscard]] HalfSpace inner_side(const Vec3& corner, const Vec3& b, const Vec3& c);

// The point of the intersection of the half-spaces farthest from the nearest of their planes
// (negative if it is empty), found from start by Newton's method on a soft minimum of the
// distances sharpened step by step; size is the cell's scale (its edge length).
[[nodiscard]] Vec3 deepest_point(const std::vector<HalfSpace>& sides, Vec3 start, double size);

}  // namespace basinmesh::assembly
