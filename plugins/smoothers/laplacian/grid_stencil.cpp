#include "grid_stencil.hpp"

#include <sys/mman.h>

#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>

namespace basinmesh::smoothing {

namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20U;
constexpr std::size_t kKeptAtMost = std::size_t{1} << 30U;

std::size_t rounded(std::size_t bytes) { return (bytes + kHuge - 1) / kHuge * kHuge; }
bool large(std::size_t bytes) { return bytes >= 2 * kHuge; }

struct KeptBlocks {
  std::mutex lock;
  int users = 0;
  std::size_t bytes = 0;
  std::vector<std::pair<std::size_t, void*>> blocks;  // rounded size, block
};
KeptBlocks& kept() {
  static KeptBlocks k;
  return k;
}

}  // namespace

void* allocate_large(std::size_t bytes) {
  if (!large(bytes)) {
    void* p = std::malloc(bytes > 0 ? bytes : 1);
    if (!p) throw std::bad_alloc();
    return p;
  }
  const std::size_t size = rounded(bytes);
  {
    KeptBlocks& k = kept();
    const std::lock_guard guard(k.lock);
    for (auto it = k.blocks.begin(); it != k.blocks.end(); ++it)
      if (it->first == size) {
        void* p = it->second;
        k.bytes -= size;
        k.blocks.erase(it);
        return p;
      }
  }
  void* p = std::aligned_alloc(kHuge, size);
  if (!p) throw std::bad_alloc();
  madvise(p, size, MADV_HUGEPAGE);  // a hint: fine if refused
  return p;
}

void free_large(void* p, std::size_t bytes) noexcept {
  if (large(bytes)) {
    KeptBlocks& k = kept();
    const std::lock_guard guard(k.lock);
    if (k.users > 0 && k.bytes + rounded(bytes) <= kKeptAtMost) {
      try {
        k.blocks.emplace_back(rounded(bytes), p);
        k.bytes += rounded(bytes);
        return;
      } catch (...) {  // no room to note it: free it
      }
    }
  }
  std::free(p);
}

LargeBlockReuse::LargeBlockReuse() {
  KeptBlocks& k = kept();
  const std::lock_guard guard(k.lock);
  ++k.users;
}

LargeBlockReuse::~LargeBlockReuse() {
  KeptBlocks& k = kept();
  const std::lock_guard guard(k.lock);
  if (--k.users > 0) return;
  for (const auto& [size, p] : k.blocks) std::free(p);
  k.blocks.clear();
  k.bytes = 0;
}

namespace {

// (A x without the centre) at node v, for both columns. The west neighbour comes last: in a
// forward sweep it is the node just updated, so little waits for it.
template <class T>
Pair neighbours(const BasicStencil<T>& a, const GridField& x, std::size_t v,
                const std::array<std::ptrdiff_t, 8>& offset) {
  const auto& row = a.a[v];
  double s0 = 0, s1 = 0;
  for (const int d : {0, 1, 2, 3, 5, 6, 7}) {
    const Pair& n = x[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + offset[d])];
    s0 += static_cast<double>(row[1 + d]) * n[0];
    s1 += static_cast<double>(row[1 + d]) * n[1];
  }
  const Pair& west = x[v - 1];
  return {s0 + static_cast<double>(row[5]) * west[0], s1 + static_cast<double>(row[5]) * west[1]};
}

template <class T>
std::array<std::ptrdiff_t, 8> offsets(const BasicStencil<T>& a) {
  std::array<std::ptrdiff_t, 8> o{};
  for (int d = 0; d < 8; ++d) o[d] = a.offset(d);
  return o;
}

}  // namespace

// Every free row's (A x)_v handed to `row`, which writes out[v] and adds to the sums; 0 on fixed rows.
template <class T, class Row>
Pair each_row(const BasicStencil<T>& a, const GridField& x, GridField& out, Row&& row) {
  const auto offset = offsets(a);
  Pair sums{0, 0};
  for (std::uint32_t j = 0; j < a.nj; ++j)
    for (std::size_t v = a.at(0, j), end = v + a.ni; v < end; ++v) {
      if (!a.free[v]) {
        out[v] = {0, 0};
        continue;
      }
      const Pair s = neighbours(a, x, v, offset);
      const double c = a.a[v][0];
      row(v, Pair{s[0] + c * x[v][0], s[1] + c * x[v][1]}, sums);
    }
  return sums;
}

template <class T>
Pair residual(const BasicStencil<T>& a, const GridField& b, const GridField& x, GridField& r) {
  return each_row(a, x, r, [&](std::size_t v, const Pair& ax, Pair& norms) {
    r[v] = {b[v][0] - ax[0], b[v][1] - ax[1]};
    norms[0] += r[v][0] * r[v][0];
    norms[1] += r[v][1] * r[v][1];
  });
}

template <class T>
void gauss_seidel_sweep(const BasicStencil<T>& a, const GridField& b, GridField& x, bool backward) {
  const auto offset = offsets(a);
  // The neighbour updated just before (west going forward, east going back) enters last, through
  // one multiply-add: the rest of the update does not wait for it.
  const int last = backward ? 0 : 4;
  std::array<int, 7> others{};
  for (int d = 0, k = 0; d < 8; ++d)
    if (d != last) others[k++] = d;
  auto relax = [&](std::size_t v) {
    if (!a.free[v]) return;
    const auto& row = a.a[v];
    const double inverse = 1 / static_cast<double>(row[0]);
    double s0 = b[v][0], s1 = b[v][1];
    for (const int d : others) {
      const Pair& n = x[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + offset[d])];
      s0 -= static_cast<double>(row[1 + d]) * n[0];
      s1 -= static_cast<double>(row[1 + d]) * n[1];
    }
    const double w = static_cast<double>(row[1 + last]) * inverse;
    const Pair& n = x[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + offset[last])];
    x[v] = {s0 * inverse - w * n[0], s1 * inverse - w * n[1]};
  };
  if (!backward) {
    for (std::uint32_t j = 0; j < a.nj; ++j)
      for (std::size_t v = a.at(0, j), end = v + a.ni; v < end; ++v) relax(v);
  } else {
    for (std::uint32_t j = a.nj; j-- > 0;)
      for (std::size_t v = a.at(a.ni - 1, j) + 1, first = a.at(0, j); v-- > first;) relax(v);
  }
}

Pair multiply(const GridStencil& a, const GridField& x, GridField& y) {
  return each_row(a, x, y, [&](std::size_t v, const Pair& ax, Pair& dots) {
    y[v] = ax;
    dots[0] += x[v][0] * ax[0];
    dots[1] += x[v][1] * ax[1];
  });
}

Pair squared_norms(const GridStencil& a, const GridField& b) {
  Pair norms{0, 0};
  for (std::size_t v = 0; v < a.size(); ++v)
    if (a.free[v]) {
      norms[0] += b[v][0] * b[v][0];
      norms[1] += b[v][1] * b[v][1];
    }
  return norms;
}

template Pair residual(const BasicStencil<double>&, const GridField&, const GridField&, GridField&);
template void gauss_seidel_sweep(const BasicStencil<double>&, const GridField&, GridField&, bool);

}  // namespace basinmesh::smoothing
