#pragma once
// A 9-point stencil on a structured ni x nj grid, stored per node: no sparse matrix, the
// neighbours are implicit in (i,j), so a sweep reads each coefficient once and in order.
// Fixed (Dirichlet) nodes are identity rows and no free node couples to them: their values
// are already in the right-hand side. A ghost layer one node wide (fixed, all zero) surrounds
// the grid so that no kernel has to test for the border.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace basinmesh::smoothing {

// Large arrays on 2 MiB pages where the kernel allows it (madvise): the arrays of a 1000 x 1000
// grid are new in every solve, and on 4 KiB pages their first touch costs a page fault every
// 4 KiB, which on a virtual machine took longer than the whole multigrid iteration.
void* allocate_large(std::size_t bytes);
void free_large(void* p, std::size_t bytes) noexcept;

// While one of these lives, large blocks that are freed are kept (up to 1 GiB in all) and handed
// out again to an allocation of the same size: a stage that solves horizon after horizon takes
// its pages from the kernel once per thread. The kernel gives every new page zeroed, which was a
// fifth of a 1000 x 1000 solve. The last one to go frees what is kept.
class LargeBlockReuse {
 public:
  LargeBlockReuse();
  ~LargeBlockReuse();
  LargeBlockReuse(const LargeBlockReuse&) = delete;
  LargeBlockReuse& operator=(const LargeBlockReuse&) = delete;
};

template <class T>
struct LargePageAllocator {
  using value_type = T;
  LargePageAllocator() = default;
  template <class U>
  explicit LargePageAllocator(const LargePageAllocator<U>& /*other*/) {}
  T* allocate(std::size_t n) { return static_cast<T*>(allocate_large(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { free_large(p, n * sizeof(T)); }
  friend bool operator==(const LargePageAllocator&, const LargePageAllocator&) { return true; }
};
template <class T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

// Coefficient k of a node's row: 0 the node itself, 1 + d its neighbour in direction d.
inline constexpr std::array<std::array<int, 2>, 8> kStencilDirection{
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};  // E NE N NW W SW S SE

using Pair = std::array<double, 2>;   // x and y: the two right-hand sides share the matrix
using GridField = LargeVector<Pair>;  // one pair per node, indexed like the stencil (ghosts included)

template <class T>
struct BasicStencil {
  std::uint32_t ni = 0, nj = 0;
  LargeVector<std::array<T, 9>> a;  // per node (ghosts included): centre, then E NE N NW W SW S SE
  std::vector<std::uint8_t> free;   // 0 for fixed nodes and the ghosts

  BasicStencil() = default;
  BasicStencil(std::uint32_t ni_, std::uint32_t nj_)  // every node fixed at first
      : ni(ni_), nj(nj_), a(size(), std::array<T, 9>{1}), free(size(), 0) {}

  [[nodiscard]] std::size_t stride() const { return static_cast<std::size_t>(ni) + 2; }
  [[nodiscard]] std::size_t size() const { return stride() * (static_cast<std::size_t>(nj) + 2); }
  [[nodiscard]] std::size_t at(std::uint32_t i, std::uint32_t j) const { return (j + 1) * stride() + i + 1; }
  // Index distance from a node to the node of its coefficient 1 + d.
  [[nodiscard]] std::ptrdiff_t offset(int d) const {
    return kStencilDirection[d][0] + kStencilDirection[d][1] * static_cast<std::ptrdiff_t>(stride());
  }
  [[nodiscard]] GridField field() const { return GridField(size(), Pair{0, 0}); }
};
using GridStencil = BasicStencil<double>;

// r = b - A x on the free nodes, 0 on the fixed ones; returns the squared norm of each column of r.
template <class T>
Pair residual(const BasicStencil<T>& a, const GridField& b, const GridField& x, GridField& r);

// One Gauss-Seidel sweep over the free nodes, row by row (backward: the reverse order, so that a
// forward sweep followed by a backward one is symmetric).
template <class T>
void gauss_seidel_sweep(const BasicStencil<T>& a, const GridField& b, GridField& x, bool backward = false);

// y = A x on the free nodes, 0 on the fixed ones; returns <x, y> for each column.
Pair multiply(const GridStencil& a, const GridField& x, GridField& y);

// The squared norms of the two columns of b over the free nodes.
Pair squared_norms(const GridStencil& a, const GridField& b);

}  // namespace basinmesh::smoothing
