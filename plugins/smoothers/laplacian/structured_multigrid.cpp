#include "structured_multigrid.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace basinmesh::smoothing {
namespace {

// A fine line's parents on the coarser level, in padded coordinates: a C-line is coarse line p0
// (p1 = p0), an F-line lies between coarse lines p0 and p1.
struct Interpolation {
  std::uint32_t p0 = 0, p1 = 0;
  bool between = false;
};

// Coarse line k is fine line 2k, and the last fine line is always a coarse one (so odd and even
// sizes both work); fewer than 3 lines are not coarsened (semi-coarsening in the other direction).
std::vector<Interpolation> coarsen_lines(std::uint32_t n, std::uint32_t& m) {
  std::vector<Interpolation> p(n);
  m = n < 3 ? n : n / 2 + 1;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (n < 3 || i % 2 == 0)
      p[i].p0 = p[i].p1 = (n < 3 ? i : i / 2) + 1;
    else if (i == n - 1)
      p[i].p0 = p[i].p1 = m;
    else
      p[i] = {(i - 1) / 2 + 1, (i + 1) / 2 + 1, true};
  }
  return p;
}

// Prolongation weights of a fine node on its parents (y.p0,x.p0), (y.p0,x.p1), (y.p1,x.p0), (y.p1,x.p1).
using Weights4 = std::array<float, 4>;

// Operator-dependent prolongation (Dendy's black-box multigrid): a node between two coarse nodes
// takes the weights of its row collapsed across the line, a node between four the weights its
// stencil gives through its neighbours. Bilinear interpolation ignores the weights and loses
// the coarse correction where they jump from node to node, as clamped cotangent weights on a
// jittered grid do. Falls back to bilinear where the collapsed row is not an M-matrix row.
// Zero on fixed nodes (their correction is 0).
LargeVector<Weights4> prolongation(const GridStencil& a, const std::vector<Interpolation>& ci,
                                   const std::vector<Interpolation>& cj) {
  LargeVector<Weights4> w(a.size(), Weights4{});
  auto c = [&](std::size_t v, int d) { return a.a[v][1 + d]; };  // d: E NE N NW W SW S SE
  auto set = [&](std::size_t v, Weights4 value, const Weights4& bilinear) {
    for (const float x : value)
      if (!(x >= 0)) value = bilinear;
    w[v] = value;
  };
  for (int pass = 0; pass < 2; ++pass)  // nodes between four coarse nodes use their neighbours' weights
    for (std::uint32_t j = 0; j < a.nj; ++j)
      for (std::uint32_t i = 0; i < a.ni; ++i) {
        const std::size_t v = a.at(i, j);
        const bool fx = ci[i].between, fy = cj[j].between;
        if (!a.free[v] || (pass == 1) != (fx && fy)) continue;
        const double centre = a.a[v][0];
        if (!fx && !fy) {
          w[v] = {1, 0, 0, 0};
        } else if (fx && !fy) {
          const double rc = centre + c(v, 2) + c(v, 6);
          set(v,
              {static_cast<float>(-(c(v, 3) + c(v, 4) + c(v, 5)) / rc),
               static_cast<float>(-(c(v, 0) + c(v, 1) + c(v, 7)) / rc), 0, 0},
              {0.5F, 0.5F, 0, 0});
        } else if (!fx && fy) {
          const double rc = centre + c(v, 0) + c(v, 4);
          set(v,
              {static_cast<float>(-(c(v, 5) + c(v, 6) + c(v, 7)) / rc), 0,
               static_cast<float>(-(c(v, 1) + c(v, 2) + c(v, 3)) / rc), 0},
              {0.5F, 0, 0.5F, 0});
        } else {
          auto n = [&](int d) { return w[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + a.offset(d))]; };
          const std::array<double, 4> sum{
              c(v, 5) + c(v, 6) * n(6)[0] + c(v, 4) * n(4)[0], c(v, 7) + c(v, 6) * n(6)[1] + c(v, 0) * n(0)[0],
              c(v, 3) + c(v, 2) * n(2)[0] + c(v, 4) * n(4)[2], c(v, 1) + c(v, 2) * n(2)[1] + c(v, 0) * n(0)[2]};
          Weights4 value{};
          for (int k = 0; k < 4; ++k) value[k] = static_cast<float>(-sum[k] / centre);
          set(v, value, {0.25F, 0.25F, 0.25F, 0.25F});
        }
      }
  return w;
}

// The coefficient index of the coarse neighbour at (di, dj), each in -1..1.
constexpr std::array<std::array<int, 3>, 3> kCoefficientAt{{{6, 7, 8}, {5, 0, 1}, {4, 3, 2}}};

// Where the parents of a fine line's neighbours (d = -1, 0, 1) lie, relative to the line's own
// first parent p0, shifted by one: 0..3 for -1..2 (a C-line's neighbours reach -1..1, an
// F-line's 0..1, and 2 is where an F-line's second parent sees its own +1 neighbour).
struct LineWindow {
  std::array<std::array<std::uint8_t, 2>, 3> at{};  // [d + 1][parent]
  std::array<bool, 3> inside{};                     // false for the ghost line beyond the border
  std::uint8_t second = 0;                          // the line's own p1 - p0 (0 or 1)
  enum Kind : std::uint8_t { c_line, f_line, other } kind = other;

  [[nodiscard]] bool same(const LineWindow& o) const { return at == o.at && inside == o.inside && second == o.second; }
};

// The windows of every line but those at the borders: as constants, they let the compiler keep a
// node's row of A P in registers.
constexpr LineWindow kCLine{{{{0, 1}, {1, 1}, {1, 2}}}, {true, true, true}, 0, LineWindow::c_line};
constexpr LineWindow kFLine{{{{1, 1}, {1, 2}, {2, 2}}}, {true, true, true}, 1, LineWindow::f_line};

std::vector<LineWindow> line_windows(const std::vector<Interpolation>& c) {
  const auto n = static_cast<std::ptrdiff_t>(c.size());
  std::vector<LineWindow> out(c.size());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    LineWindow& w = out[static_cast<std::size_t>(i)];
    const std::uint32_t base = c[static_cast<std::size_t>(i)].p0;
    w.second = static_cast<std::uint8_t>(c[static_cast<std::size_t>(i)].p1 - base);
    for (int d = -1; d <= 1; ++d) {
      if (i + d < 0 || i + d >= n) continue;
      const Interpolation& g = c[static_cast<std::size_t>(i + d)];
      w.inside[d + 1] = true;
      w.at[d + 1] = {static_cast<std::uint8_t>(g.p0 + 1 - base), static_cast<std::uint8_t>(g.p1 + 1 - base)};
    }
    w.kind = w.same(kCLine) ? LineWindow::c_line : w.same(kFLine) ? LineWindow::f_line : LineWindow::other;
  }
  return out;
}

// Fine node f's part of P^T A P: its row of A P (the sum over its stencil neighbours g of
// a_fg w_gJ) gathered on the 4 x 4 coarse window around its first parent, then w_fI times that
// row scattered to each of its parents I, whose stencils start at `to` (the first parent).
[[gnu::always_inline]] inline void galerkin_node(const LineWindow& x, const LineWindow& y, const GridStencil& fine,
                                                 const LargeVector<Weights4>& w, std::size_t f,
                                                 std::array<double, 9>* to, std::size_t coarse_stride) {
  const auto& row = fine.a[f];
  std::array<std::array<double, 4>, 4> ap{};  // [y][x], both 0..3 for -1..2 around f's p0
#pragma GCC unroll 9
  for (int k = 0; k < 9; ++k) {
    const int di = k == 0 ? 0 : kStencilDirection[k - 1][0], dj = k == 0 ? 0 : kStencilDirection[k - 1][1];
    if (!x.inside[di + 1] || !y.inside[dj + 1]) continue;
    const Weights4& wg =
        w[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(f) + (k == 0 ? 0 : fine.offset(k - 1)))];
    const auto& gx = x.at[di + 1];
    const auto& gy = y.at[dj + 1];
    ap[gy[0]][gx[0]] += row[k] * static_cast<double>(wg[0]);
    ap[gy[0]][gx[1]] += row[k] * static_cast<double>(wg[1]);
    ap[gy[1]][gx[0]] += row[k] * static_cast<double>(wg[2]);
    ap[gy[1]][gx[1]] += row[k] * static_cast<double>(wg[3]);
  }
  const Weights4& wf = w[f];
  for (int ay = 0; ay <= y.second; ++ay)
    for (int ax = 0; ax <= x.second; ++ax) {
      auto& sum = to[static_cast<std::size_t>(ay) * coarse_stride + static_cast<std::size_t>(ax)];
      const auto weight = static_cast<double>(wf[ax + 2 * ay]);
#pragma GCC unroll 3
      for (int dj = 0; dj < 3; ++dj)
#pragma GCC unroll 3
        for (int di = 0; di < 3; ++di)
          sum[static_cast<std::size_t>(kCoefficientAt[dj][di])] += weight * ap[ay + dj][ax + di];
    }
}

// P^T A P with P zero on fixed fine nodes, node by node (galerkin_node). I and J are at most one
// coarse line apart, so the coarse stencil is 9-point again. A coarse node that no free fine node
// sees, or whose diagonal is not positive, is fixed (dropped, row and column, so that symmetry
// is kept).
GridStencil galerkin(const GridStencil& fine, const std::vector<Interpolation>& ci,
                     const std::vector<Interpolation>& cj, const LargeVector<Weights4>& w, std::uint32_t mi,
                     std::uint32_t mj) {
  GridStencil coarse(mi, mj);
  const std::size_t cs = coarse.stride();
  auto& sum = coarse.a;  // summed in place, then checked
  std::fill(sum.begin(), sum.end(), std::array<double, 9>{});
  const std::vector<LineWindow> wx = line_windows(ci), wy = line_windows(cj);
  for (std::uint32_t j = 0; j < fine.nj; ++j)
    for (std::uint32_t i = 0; i < fine.ni; ++i) {
      const std::size_t f = fine.at(i, j);
      if (!fine.free[f]) continue;
      const LineWindow &x = wx[i], &y = wy[j];
      std::array<double, 9>* to = &sum[cj[j].p0 * cs + ci[i].p0];
      if (x.kind == LineWindow::c_line && y.kind == LineWindow::c_line)
        galerkin_node(kCLine, kCLine, fine, w, f, to, cs);
      else if (x.kind == LineWindow::f_line && y.kind == LineWindow::c_line)
        galerkin_node(kFLine, kCLine, fine, w, f, to, cs);
      else if (x.kind == LineWindow::c_line && y.kind == LineWindow::f_line)
        galerkin_node(kCLine, kFLine, fine, w, f, to, cs);
      else if (x.kind == LineWindow::f_line && y.kind == LineWindow::f_line)
        galerkin_node(kFLine, kFLine, fine, w, f, to, cs);
      else
        galerkin_node(x, y, fine, w, f, to, cs);
    }
  for (std::size_t v = 0; v < coarse.size(); ++v) {
    double off = 0;
    for (int k = 1; k < 9; ++k) off += std::abs(sum[v][k]);
    if (sum[v][0] > 1e-12 * off && sum[v][0] > 0)
      coarse.free[v] = 1;
    else
      sum[v] = {1};
  }
  for (std::size_t v = 0; v < coarse.size(); ++v)
    if (coarse.free[v])
      for (int d = 0; d < 8; ++d)
        if (!coarse.free[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + coarse.offset(d))])
          coarse.a[v][1 + d] = 0;
  return coarse;
}

// A level's operator as the smoother reads it, in single precision, which halves the memory
// traffic (only the preconditioner sees it; the outer iteration uses the double-precision one).
// Any matrix: every row whole.
struct FullRow {
  float centre = 1, inverse = 1;
  std::array<float, 8> a{};  // directions E NE N NW W SW S SE
};
// A symmetric matrix: a row keeps E NE N NW; its W SW S SE are those of the neighbours there
// (a_uv = a_vu), in rows a sweep has just read: 24 bytes a node instead of 40, on a pass that
// memory bandwidth bounds.
struct HalfRow {
  float centre = 1, inverse = 1;
  std::array<float, 4> a{};  // E NE N NW
};

// Below this many nodes the coarse problem is solved directly (dense, fast at this size).
constexpr std::size_t kCoarsest = 128;

}  // namespace

struct StructuredMultigrid::Hierarchy {
  struct Level {
    std::uint32_t ni = 0, nj = 0;
    std::size_t stride = 0;
    std::array<std::ptrdiff_t, 8> offset{};
    LargeVector<FullRow> full;  // the rows: one of the two, by the matrix's symmetry
    LargeVector<HalfRow> half;
    std::vector<std::uint8_t> free;
    GridField rhs, solution;            // unused on level 0 (the caller's vectors)
    std::vector<Interpolation> ci, cj;  // this level's columns and rows from the next coarser level
    LargeVector<Weights4> weight;       // and the prolongation weights of its nodes

    Level(const GridStencil& s, bool symmetric) : ni(s.ni), nj(s.nj), stride(s.stride()), free(s.free) {
      for (int d = 0; d < 8; ++d) offset[d] = s.offset(d);
      if (symmetric)
        fill(s, half);
      else
        fill(s, full);
    }
    template <class Row>
    void fill(const GridStencil& s, LargeVector<Row>& a) {
      a.resize(s.size());
      for (std::size_t v = 0; v < s.size(); ++v) {
        if (!free[v]) continue;
        a[v].centre = static_cast<float>(s.a[v][0]);
        a[v].inverse = static_cast<float>(1 / s.a[v][0]);
        for (std::size_t d = 0; d < a[v].a.size(); ++d) a[v].a[d] = static_cast<float>(s.a[v][1 + d]);
      }
    }
    template <class Row>
    [[nodiscard]] const LargeVector<Row>& rows() const {
      if constexpr (std::is_same_v<Row, HalfRow>)
        return half;
      else
        return full;
    }
    [[nodiscard]] std::size_t row(std::uint32_t j) const { return (j + 1) * stride + 1; }
    [[nodiscard]] std::size_t neighbour(std::size_t v, int d) const {
      return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + offset[d]);
    }
    // a_d of node v (d a constant once the loops over directions are unrolled).
    template <class Row>
    [[nodiscard]] double coefficient(std::size_t v, int d) const {
      const auto& a = rows<Row>();
      if constexpr (std::is_same_v<Row, HalfRow>)
        return d < 4 ? a[v].a[static_cast<std::size_t>(d)] : a[neighbour(v, d)].a[static_cast<std::size_t>(d - 4)];
      else
        return a[v].a[static_cast<std::size_t>(d)];
    }

    // Sum of a_d x[v + offset[d]] over the directions in `order`.
    template <class Row, std::size_t N>
    Pair sum(std::size_t v, const GridField& x, const std::array<int, N>& order) const {
      double s0 = 0, s1 = 0;
#pragma GCC unroll 8
      for (const int d : order) {
        const Pair& n = x[neighbour(v, d)];
        const double c = coefficient<Row>(v, d);
        s0 += c * n[0];
        s1 += c * n[1];
      }
      return {s0, s1};
    }
    // x_v from the sum s over the other directions and x in direction `last`, the one updated
    // just before: one multiply-add away from it (no division on the chain).
    template <class Row>
    void update(std::size_t v, const GridField& b, GridField& x, const Pair& s, int last) const {
      const double inv = rows<Row>()[v].inverse, w = coefficient<Row>(v, last) * inv;
      const Pair& n = x[neighbour(v, last)];
      x[v] = {(b[v][0] - s[0]) * inv - w * n[0], (b[v][1] - s[1]) * inv - w * n[1]};
    }

    // Forward Gauss-Seidel from x = 0 (only the nodes already updated, W, SW, S, SE, count), and
    // the residual b - A x restricted to the coarser level's right-hand side (P^T r) one row
    // behind it, while the rows it reads are still in cache: one pass over the level, not two.
    template <class Row>
    void sweep_and_restrict(const GridField& b, GridField& x, Level& coarse) const {
      std::fill(coarse.rhs.begin(), coarse.rhs.end(), Pair{0, 0});
      for (std::uint32_t j = 0; j <= nj; ++j) {
        if (j < nj)
          for (std::size_t v = row(j), end = v + ni; v < end; ++v) {
            if (!free[v]) {
              x[v] = {0, 0};
              continue;
            }
            update<Row>(v, b, x, sum<Row>(v, x, std::array<int, 3>{5, 6, 7}), 4);
          }
        if (j > 0) restrict_row<Row>(j - 1, b, x, coarse);
      }
    }
    // Row j of P^T (b - A x) added to the coarser level's right-hand side.
    template <class Row>
    void restrict_row(std::uint32_t j, const GridField& b, const GridField& x, Level& coarse) const {
      const Interpolation& y = cj[j];
      for (std::uint32_t i = 0; i < ni; ++i) {
        const std::size_t v = row(j) + i;
        if (!free[v]) continue;
        const Pair s = sum<Row>(v, x, std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7});
        const double c = rows<Row>()[v].centre;
        const Pair r{b[v][0] - c * x[v][0] - s[0], b[v][1] - c * x[v][1] - s[1]};
        const Interpolation& xi = ci[i];
        const std::array<std::size_t, 4> to{y.p0 * coarse.stride + xi.p0, y.p0 * coarse.stride + xi.p1,
                                            y.p1 * coarse.stride + xi.p0, y.p1 * coarse.stride + xi.p1};
        const Weights4& w = weight[v];
        for (int k = 0; k < 4; ++k) {
          if (w[k] == 0) continue;  // most: a C-line's second parent is its first (no chain of stores to one node)
          coarse.rhs[to[k]][0] += static_cast<double>(w[k]) * r[0];
          coarse.rhs[to[k]][1] += static_cast<double>(w[k]) * r[1];
        }
      }
    }
    // x += P x_coarse on row j.
    void prolong_row(std::uint32_t j, const Level& coarse, GridField& x) const {
      const Interpolation& y = cj[j];
      for (std::uint32_t i = 0; i < ni; ++i) {
        const std::size_t v = row(j) + i;
        if (!free[v]) continue;
        const Interpolation& xi = ci[i];
        const Pair& a00 = coarse.solution[y.p0 * coarse.stride + xi.p0];
        const Pair& a01 = coarse.solution[y.p0 * coarse.stride + xi.p1];
        const Pair& a10 = coarse.solution[y.p1 * coarse.stride + xi.p0];
        const Pair& a11 = coarse.solution[y.p1 * coarse.stride + xi.p1];
        const Weights4& w = weight[v];
        for (int c = 0; c < 2; ++c)
          x[v][c] += static_cast<double>(w[0]) * a00[c] + static_cast<double>(w[1]) * a01[c] +
                     static_cast<double>(w[2]) * a10[c] + static_cast<double>(w[3]) * a11[c];
      }
    }
    // The correction prolonged and a backward Gauss-Seidel sweep, in one pass: row j is smoothed
    // once the row below it has its correction. Returns <b, x>, summed as each node gets its
    // final value (conjugate gradients need it, and b is in cache here).
    template <class Row>
    Pair correct_and_sweep_back(const Level& coarse, const GridField& b, GridField& x) const {
      Pair bx{0, 0};
      prolong_row(nj - 1, coarse, x);
      for (std::uint32_t j = nj; j-- > 0;) {
        if (j > 0) prolong_row(j - 1, coarse, x);
        for (std::size_t first = row(j), v = first + ni; v-- > first;)
          if (free[v]) {
            update<Row>(v, b, x, sum<Row>(v, x, std::array<int, 7>{1, 2, 3, 4, 5, 6, 7}), 0);
            bx[0] += b[v][0] * x[v][0];
            bx[1] += b[v][1] * x[v][1];
          }
      }
      return bx;
    }
  };
  std::vector<Level> levels;
  bool symmetric = true;
  std::vector<std::size_t> unknowns;                                 // the coarsest level's free nodes
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> coarsest;  // exact, even if singular

  // x = M^-1 b on level l; returns <b, x>.
  template <class Row>
  Pair cycle(std::size_t l, const GridField& b, GridField& x) {
    Level& level = levels[l];
    if (l + 1 == levels.size()) {
      std::fill(x.begin(), x.end(), Pair{0, 0});
      if (unknowns.empty()) return {0, 0};  // a thin grid's coarsest level may have every node fixed
      Eigen::MatrixXd rhs(static_cast<Eigen::Index>(unknowns.size()), 2);
      for (std::size_t u = 0; u < unknowns.size(); ++u)
        for (int c = 0; c < 2; ++c) rhs(static_cast<Eigen::Index>(u), c) = b[unknowns[u]][c];
      const Eigen::MatrixXd solution = coarsest.solve(rhs);
      for (std::size_t u = 0; u < unknowns.size(); ++u)
        for (int c = 0; c < 2; ++c) x[unknowns[u]][c] = solution(static_cast<Eigen::Index>(u), c);
      Pair bx{0, 0};
      for (const std::size_t v : unknowns)
        for (int c = 0; c < 2; ++c) bx[c] += b[v][c] * x[v][c];
      return bx;
    }
    Level& coarse = levels[l + 1];
    level.sweep_and_restrict<Row>(b, x, coarse);
    cycle<Row>(l + 1, coarse.rhs, coarse.solution);
    return level.correct_and_sweep_back<Row>(coarse, b, x);
  }
};

StructuredMultigrid::StructuredMultigrid(const GridStencil& fine, bool symmetric) : h_(std::make_unique<Hierarchy>()) {
  h_->symmetric = symmetric;
  GridStencil coarser;  // the Galerkin operator of the level being built (the fine one is not copied)
  const GridStencil* current_ = &fine;
  for (;;) {
    const GridStencil& current = *current_;
    Hierarchy::Level level(current, symmetric);
    if (!h_->levels.empty()) {
      level.rhs = current.field();
      level.solution = current.field();
    }
    const std::size_t nodes = static_cast<std::size_t>(current.ni) * current.nj;
    const bool last = nodes <= kCoarsest || (current.ni < 3 && current.nj < 3);
    std::uint32_t mi = 0, mj = 0;
    if (!last) {
      level.ci = coarsen_lines(current.ni, mi);
      level.cj = coarsen_lines(current.nj, mj);
      level.weight = prolongation(current, level.ci, level.cj);
    }
    h_->levels.push_back(std::move(level));
    if (last) break;
    const Hierarchy::Level& built = h_->levels.back();
    coarser = galerkin(current, built.ci, built.cj, built.weight, mi, mj);
    current_ = &coarser;
  }
  const GridStencil& current = *current_;
  // The coarsest level, dense, on its free nodes.
  std::vector<std::ptrdiff_t> index(current.size(), -1);
  for (std::size_t v = 0; v < current.size(); ++v)
    if (current.free[v]) {
      index[v] = static_cast<std::ptrdiff_t>(h_->unknowns.size());
      h_->unknowns.push_back(v);
    }
  const auto n = static_cast<Eigen::Index>(h_->unknowns.size());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index u = 0; u < n; ++u) {
    const std::size_t v = h_->unknowns[static_cast<std::size_t>(u)];
    dense(u, u) = current.a[v][0];
    for (int d = 0; d < 8; ++d) {
      const std::ptrdiff_t m = index[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(v) + current.offset(d))];
      if (m >= 0) dense(u, m) += current.a[v][1 + d];
    }
  }
  if (n > 0) h_->coarsest.compute(dense);  // Eigen's decomposition of an empty matrix crashes
}

StructuredMultigrid::~StructuredMultigrid() = default;

std::size_t StructuredMultigrid::levels() const { return h_->levels.size(); }

Pair StructuredMultigrid::precondition(const GridField& r, GridField& z) {
  return h_->symmetric ? h_->cycle<HalfRow>(0, r, z) : h_->cycle<FullRow>(0, r, z);
}

namespace {

Pair dot(const GridField& u, const GridField& v) {
  Pair s{0, 0};
  for (std::size_t k = 0; k < u.size(); ++k) {
    s[0] += u[k][0] * v[k][0];
    s[1] += u[k][1] * v[k][1];
  }
  return s;
}

double ratio(double num, double den) { return den != 0 ? num / den : 0.0; }

// x += alpha p and r -= alpha q, per column; returns the squared norms of the new r.
Pair step(GridField& x, const GridField& p, GridField& r, const GridField& q, const Pair& alpha) {
  Pair rr{0, 0};
  for (std::size_t v = 0; v < r.size(); ++v)
    for (int c = 0; c < 2; ++c) {
      x[v][c] += alpha[c] * p[v][c];
      r[v][c] -= alpha[c] * q[v][c];
      rr[c] += r[v][c] * r[v][c];
    }
  return rr;
}

// The outer iteration: what it needs to check the true residual and to stop.
struct Outer {
  const GridStencil& a;
  const GridField& b;
  GridField& x;
  Pair target{};  // squared: tolerance^2 ||b||^2 per column
  std::array<bool, 2> done{false, false};
  Pair truth{};  // the squared true residual of each column, when done
  GridField scratch;

  // Whether the recurrence says a column that is not done has converged.
  [[nodiscard]] bool claims(const Pair& claimed) const {
    return (!done[0] && claimed[0] <= target[0]) || (!done[1] && claimed[1] <= target[1]);
  }
  // When a column's recurrence says it has converged: true residual, kept in r if it has not.
  bool check(const Pair& claimed, GridField& r) {
    if (!claims(claimed)) return false;
    if (scratch.empty()) scratch = a.field();
    const Pair now = residual(a, b, x, scratch);
    for (int c = 0; c < 2; ++c) {
      if (done[c] || claimed[c] > target[c]) continue;
      if (now[c] <= target[c]) {
        done[c] = true;
        truth[c] = now[c];  // a done column does not move any more
      } else {
        for (std::size_t v = 0; v < r.size(); ++v) r[v][c] = scratch[v][c];
      }
    }
    return done[0] && done[1];
  }
};

// r -= alpha q per column; returns the squared norms of the new r.
Pair step_residual(GridField& r, const GridField& q, const Pair& alpha) {
  Pair rr{0, 0};
  for (std::size_t v = 0; v < r.size(); ++v)
    for (int c = 0; c < 2; ++c) {
      r[v][c] -= alpha[c] * q[v][c];
      rr[c] += r[v][c] * r[v][c];
    }
  return rr;
}

// Preconditioned CG. x += alpha p waits for the pass that updates p, which reads p anyway, unless
// the residual says a column has converged (the check needs x).
void conjugate_gradients(StructuredMultigrid& mg, Outer& o, GridField& r, int max_iterations, MultigridResult& result) {
  GridField z = o.a.field(), p, q = o.a.field();
  Pair rz = mg.precondition(r, z);
  p = z;
  for (int it = 1; it <= max_iterations; ++it) {
    const Pair pq = multiply(o.a, p, q);
    Pair alpha{};
    for (int c = 0; c < 2; ++c) alpha[c] = o.done[c] ? 0 : ratio(rz[c], pq[c]);
    const Pair rr = step_residual(r, q, alpha);
    result.iterations = static_cast<std::size_t>(it);
    if (o.claims(rr)) {
      for (std::size_t v = 0; v < p.size(); ++v)
        for (int c = 0; c < 2; ++c) o.x[v][c] += alpha[c] * p[v][c];
      alpha = {0, 0};
      if (o.check(rr, r)) return;
    }
    const Pair next = mg.precondition(r, z);
    Pair beta{};
    for (int c = 0; c < 2; ++c) beta[c] = o.done[c] ? 0 : ratio(next[c], rz[c]);
    rz = next;
    for (std::size_t v = 0; v < p.size(); ++v)
      for (int c = 0; c < 2; ++c) {
        o.x[v][c] += alpha[c] * p[v][c];
        p[v][c] = z[v][c] + beta[c] * p[v][c];
      }
  }
}

// Right-preconditioned BiCGSTAB (van der Vorst), for the non-symmetric mean-value weights.
void bicgstab(StructuredMultigrid& mg, Outer& o, GridField& r, int max_iterations, MultigridResult& result) {
  const GridField rhat = r;
  GridField p = o.a.field(), v = o.a.field(), ph = o.a.field(), sh = o.a.field(), t = o.a.field();
  Pair rho{1, 1}, alpha{1, 1}, omega{1, 1};
  for (int it = 1; it <= max_iterations; ++it) {
    const Pair next = dot(rhat, r);
    Pair beta{};
    for (int c = 0; c < 2; ++c) beta[c] = o.done[c] ? 0 : ratio(next[c], rho[c]) * ratio(alpha[c], omega[c]);
    rho = next;
    for (std::size_t k = 0; k < p.size(); ++k)
      for (int c = 0; c < 2; ++c) p[k][c] = r[k][c] + beta[c] * (p[k][c] - omega[c] * v[k][c]);
    mg.precondition(p, ph);
    multiply(o.a, ph, v);
    const Pair rv = dot(rhat, v);
    for (int c = 0; c < 2; ++c) alpha[c] = o.done[c] ? 0 : ratio(rho[c], rv[c]);
    const Pair ss = step(o.x, ph, r, v, alpha);  // r is s now
    result.iterations = static_cast<std::size_t>(it);
    if (o.check(ss, r)) return;
    mg.precondition(r, sh);
    multiply(o.a, sh, t);
    const Pair ts = dot(t, r), tt = dot(t, t);
    for (int c = 0; c < 2; ++c) omega[c] = o.done[c] ? 0 : ratio(ts[c], tt[c]);
    const Pair rr = step(o.x, sh, r, t, omega);
    if (o.check(rr, r)) return;
  }
}

}  // namespace

MultigridResult solve_multigrid(const GridStencil& a, const GridField& b, GridField& x,
                                const MultigridSettings& settings) {
  MultigridResult result;
  const Pair bb = squared_norms(a, b);
  Outer o{a, b, x, {}, {false, false}, {}, {}};
  for (int c = 0; c < 2; ++c) o.target[c] = settings.tolerance * settings.tolerance * std::max(bb[c], 1e-300);
  GridField r = a.field();
  const Pair r0 = residual(a, b, x, r);
  for (int c = 0; c < 2; ++c) {
    o.done[c] = r0[c] <= o.target[c];
    o.truth[c] = r0[c];
  }
  if (!o.done[0] || !o.done[1]) {
    StructuredMultigrid mg(a, settings.symmetric);
    result.levels = mg.levels();
    if (settings.symmetric)
      conjugate_gradients(mg, o, r, settings.max_iterations, result);
    else
      bicgstab(mg, o, r, settings.max_iterations, result);
  }
  const Pair rr = o.done[0] && o.done[1] ? o.truth : residual(a, b, x, r);
  for (int c = 0; c < 2; ++c)
    result.residual = std::max(result.residual, std::sqrt(rr[c]) / std::sqrt(std::max(bb[c], 1e-300)));
  result.converged = result.residual <= settings.tolerance;
  return result;
}

}  // namespace basinmesh::smoothing
