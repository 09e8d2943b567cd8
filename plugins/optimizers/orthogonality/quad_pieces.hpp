#pragma once
// A quad's corners as each of its pieces sees them: (di, dj) from the quad's node (i,j) and the
// sector of that corner the piece uses (grid_stack.hpp's sectors, which pick a split node's copy).
// A whole quad is one piece; a quad a fault cuts along a diagonal is two triangles.
#include <basinmesh/data/geometry.hpp>

#include <array>
#include <cstdint>

namespace basinmesh::optimization {

struct CornerAt {
  std::uint32_t di, dj;
  int sector;
};
inline constexpr std::array<CornerAt, 4> kWhole{{{0, 0, 0}, {1, 0, 2}, {1, 1, 4}, {0, 1, 6}}};
inline constexpr std::array<std::array<CornerAt, 3>, 2> kDiagonalPieces{
    {{{{0, 0, 0}, {1, 0, 2}, {1, 1, 5}}}, {{{0, 0, 1}, {1, 1, 4}, {0, 1, 6}}}}};
inline constexpr std::array<std::array<CornerAt, 3>, 2> kAntiDiagonalPieces{
    {{{{0, 0, 0}, {1, 0, 3}, {0, 1, 6}}}, {{{1, 0, 2}, {1, 1, 4}, {0, 1, 7}}}}};

// The turn of o -> a -> b seen from above: positive counter-clockwise.
inline double plan_turn(const Vec3& o, const Vec3& a, const Vec3& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

}  // namespace basinmesh::optimization
