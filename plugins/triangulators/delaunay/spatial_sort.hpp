#pragma once
// The insertion order of an incremental triangulation: a biased randomised insertion order (Amenta,
// Choi and Rote: rounds of doubling size, each point's round chosen at random) with the points of each
// round along a Hilbert curve, so that every walk from the last inserted point is short and no input
// order (sorted, on a grid, on a line) makes insertion quadratic. Deterministic: a fixed seed.
#include "huge_page_allocator.hpp"

#include <basinmesh/data/geometry.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace basinmesh::delaunay {

// At most 2^28 points.
HugeVector<std::int32_t> insertion_order(std::span<const Vec2> points);

// The index of cell (x, y) of a 2^16 x 2^16 grid along the Hilbert curve that fills it.
std::uint32_t hilbert_index(std::uint32_t x, std::uint32_t y);

}  // namespace basinmesh::delaunay
