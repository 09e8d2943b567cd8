#include "spatial_sort.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace basinmesh::delaunay {

namespace {

// The bits of x spread to the even positions.
std::uint32_t interleave(std::uint32_t x) {
  x = (x | (x << 8)) & 0x00FF00FFU;
  x = (x | (x << 4)) & 0x0F0F0F0FU;
  x = (x | (x << 2)) & 0x33333333U;
  return (x | (x << 1)) & 0x55555555U;
}

// splitmix64: a small, portable generator, so the order is the same with every standard library.
std::uint64_t next_random(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Stable LSD radix sort by the bits from `low` up, a byte per pass, skipping the bytes all items share.
void radix_sort(HugeVector<std::uint64_t>& items, int low) {
  HugeVector<std::uint64_t> buffer(items.size());
  for (int shift = low; shift < 64; shift += 8) {
    std::array<std::size_t, 257> count{};
    for (const auto item : items) ++count[((item >> shift) & 0xFF) + 1];
    if (std::any_of(count.begin() + 1, count.end(), [&](std::size_t c) { return c == items.size(); })) continue;
    for (std::size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
    for (const auto item : items) buffer[count[(item >> shift) & 0xFF]++] = item;
    items.swap(buffer);
  }
}

constexpr int kIdBits = 28;  // the point id in the low bits of its sort key

}  // namespace

// Hilbert index by a prefix scan over the bits instead of a loop over them (the method of
// "2D Hilbert curves in O(1)", rawrunprotected.com, 2016); the test checks it against the loop.
std::uint32_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  std::uint32_t A, B, C, D;
  {
    const std::uint32_t a = x ^ y, b = 0xFFFF ^ a, c = 0xFFFF ^ (x | y), d = x & (y ^ 0xFFFF);
    A = a | (b >> 1);
    B = (a >> 1) ^ a;
    C = ((c >> 1) ^ (b & (d >> 1))) ^ c;
    D = ((a & (c >> 1)) ^ (d >> 1)) ^ d;
  }
  for (const int shift : {2, 4}) {
    const std::uint32_t a = A, b = B, c = C, d = D;
    A = (a & (a >> shift)) ^ (b & (b >> shift));
    B = (a & (b >> shift)) ^ (b & ((a ^ b) >> shift));
    C ^= (a & (c >> shift)) ^ (b & (d >> shift));
    D ^= (b & (c >> shift)) ^ ((a ^ b) & (d >> shift));
  }
  {
    const std::uint32_t a = A, b = B, c = C, d = D;
    C ^= (a & (c >> 8)) ^ (b & (d >> 8));
    D ^= (b & (c >> 8)) ^ ((a ^ b) & (d >> 8));
  }
  const std::uint32_t a = C ^ (C >> 1), b = D ^ (D >> 1);
  const std::uint32_t i0 = x ^ y, i1 = b | (0xFFFF ^ (i0 | a));
  return (interleave(i1) << 1) | interleave(i0);
}

HugeVector<std::int32_t> insertion_order(std::span<const Vec2> points) {
  const auto n = points.size();
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (const auto& p : points)
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  // One scale for both axes keeps the curve's cells square.
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  const double to_cell = extent > 0 ? 65535.0 / extent : 0.0;
  HugeVector<std::uint64_t> keyed(n);
  // A point is in the last round with probability 7/8, in the one before with 7/64, and so on
  // (CGAL's multiscale ratio); rounds go from the smallest, each along the curve.
  std::uint64_t state = 0x5DEECE66DULL;
  std::uint64_t bits = 0;
  int left = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t round = 0;
    for (;; ++round) {
      if (left < 3) {
        bits = next_random(state);
        left = 64;
      }
      const bool up = (bits & 7) == 0;
      bits >>= 3;
      left -= 3;
      if (!up || round == 15) break;
    }
    const auto x = static_cast<std::uint32_t>((points[i][0] - lo[0]) * to_cell);
    const auto y = static_cast<std::uint32_t>((points[i][1] - lo[1]) * to_cell);
    keyed[i] = ((((15 - round) << 32) | hilbert_index(x, y)) << kIdBits) | i;
  }
  radix_sort(keyed, kIdBits);
  HugeVector<std::int32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::int32_t>(keyed[i] & ((1U << kIdBits) - 1));
  return order;
}

}  // namespace basinmesh::delaunay
