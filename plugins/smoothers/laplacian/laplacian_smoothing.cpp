#include "laplacian_smoothing.hpp"

#include "triangle_locator.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <thread>

namespace basinmesh::smoothing {
namespace {

constexpr std::array<std::array<int, 2>, 8> kDirection{
    {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};

int direction_of(int di, int dj) {
  for (int d = 0; d < 8; ++d)
    if (kDirection[d][0] == di && kDirection[d][1] == dj) return d;
  return -1;
}

// A triangle of the reference triangulation: grid corners (offsets from the quad), the sector
// each uses there, and the share of the weight it carries.
struct Corner {
  int di, dj, sector;
};
struct Piece {
  std::array<Corner, 3> c;
  double share;
};

std::vector<Piece> pieces_of(const std::array<std::int16_t, 4>& walls, bool both_diagonals) {
  if (walls[kDiagonal] >= 0)
    return {{{{{0, 0, 0}, {1, 0, 2}, {1, 1, 5}}}, 1.0}, {{{{0, 0, 1}, {1, 1, 4}, {0, 1, 6}}}, 1.0}};
  if (walls[kAntiDiagonal] >= 0)
    return {{{{{0, 0, 0}, {1, 0, 3}, {0, 1, 6}}}, 1.0}, {{{{1, 0, 2}, {1, 1, 4}, {0, 1, 7}}}, 1.0}};
  const Corner a{0, 0, 0}, b{1, 0, 2}, c{1, 1, 4}, d{0, 1, 6};
  if (!both_diagonals) return {{{a, b, c}, 1.0}, {{a, c, d}, 1.0}};
  return {{{a, b, c}, 0.5}, {{a, c, d}, 0.5}, {{a, b, d}, 0.5}, {{b, c, d}, 0.5}};
}

Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double cross_norm(const Vec3& a, const Vec3& b) {
  return std::hypot(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

class HorizonSmoother {
 public:
  HorizonSmoother(const GridStack& grids, const UnfoldedHorizon& unfolded, const SmoothSettings& settings)
      : grids_(grids), unfolded_(unfolded), settings_(settings) {
    plan_.uv.reserve(unfolded.xyz.size());
    for (const auto& p : unfolded.xyz) plan_.uv.push_back({p[0], p[1]});
    plan_.triangles = unfolded.triangle_xyz;
    locator_ = std::make_unique<mapping::TriangleLocator>(plan_);
  }

  SmoothReport run(HorizonGrid& g) {
    SmoothReport report;
    const std::size_t n = grids_.nodes_per_horizon();
    std::vector<std::int64_t> unknown(n, -1);
    std::int64_t count = 0;
    for (std::uint32_t j = 0; j < grids_.nj; ++j)
      for (std::uint32_t i = 0; i < grids_.ni; ++i) {
        const std::size_t v = grids_.node(i, j);
        if (!(g.flags[v] & (kBorder | kFaultPath | kCorner | kRigid)) && !next_to_fault(g, i, j)) unknown[v] = count++;
      }
    if (count == 0) return report;
    const auto w = weights(g, report);
    // The system: for every free node, the weighted mean of its neighbours.
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 2), x0(count, 2);
    bool symmetric = settings_.weights != Weights::mean_value;
    for (std::uint32_t j = 0; j < grids_.nj; ++j)
      for (std::uint32_t i = 0; i < grids_.ni; ++i) {
        const std::size_t v = grids_.node(i, j);
        if (unknown[v] < 0) continue;
        x0(unknown[v], 0) = g.xyz[v][0];
        x0(unknown[v], 1) = g.xyz[v][1];
        double diagonal = 0;
        for (int d = 0; d < 8; ++d) {
          const double wd = w[v][d];
          if (wd == 0) continue;
          const std::size_t m = grids_.node(i + kDirection[d][0], j + kDirection[d][1]);
          diagonal += wd;
          if (unknown[m] >= 0) {
            entries.emplace_back(unknown[v], unknown[m], -wd);
          } else {  // a fixed neighbour: its plan position on the side of this node
            const Vec3& p = neighbour_xyz(g, i, j, d);
            rhs(unknown[v], 0) += wd * p[0];
            rhs(unknown[v], 1) += wd * p[1];
          }
        }
        entries.emplace_back(unknown[v], unknown[v], diagonal);
      }
    Eigen::SparseMatrix<double> a(count, count);
    a.setFromTriplets(entries.begin(), entries.end());
    const Eigen::MatrixXd x = solve(a, rhs, x0, symmetric, report);
    // Put every moved node back on its horizon, halving the step while a quad folds.
    std::vector<Vec3> old_xyz = g.xyz;
    std::vector<Vec2> old_uv = g.uv;
    for (double step = 1.0;; step *= 0.5) {
      report.kept = 0;
      for (std::size_t v = 0; v < n; ++v) {
        if (unknown[v] < 0) continue;
        const Vec2 target{old_xyz[v][0] + step * (x(unknown[v], 0) - old_xyz[v][0]),
                          old_xyz[v][1] + step * (x(unknown[v], 1) - old_xyz[v][1])};
        if (!put_back(g, v, target)) {
          g.xyz[v] = old_xyz[v];
          g.uv[v] = old_uv[v];
          ++report.kept;
        }
      }
      if (unfolded_quads(g)) break;
      ++report.backtracks;
      if (report.backtracks > 8) {  // give up on this horizon: leave it as it was
        g.xyz = old_xyz;
        g.uv = old_uv;
        return report;
      }
    }
    report.moved = static_cast<std::size_t>(count) - report.kept;
    return report;
  }

 private:
  // Nodes beside a fault path stay: the cells on a fault pillar are cut into pieces whose shape
  // the assembler checks, and moving their inner corners could fold them.
  [[nodiscard]] bool next_to_fault(const HorizonGrid& g, std::uint32_t i, std::uint32_t j) const {
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int ii = static_cast<int>(i) + di, jj = static_cast<int>(j) + dj;
        if (ii < 0 || jj < 0 || ii >= static_cast<int>(grids_.ni) || jj >= static_cast<int>(grids_.nj)) continue;
        if (g.flags[grids_.node(static_cast<std::uint32_t>(ii), static_cast<std::uint32_t>(jj))] & kFaultPath)
          return true;
      }
    return false;
  }

  // Directed weights to the 8 neighbours of every node.
  std::vector<std::array<double, 8>> weights(const HorizonGrid& g, SmoothReport& report) const {
    const std::size_t n = grids_.nodes_per_horizon();
    std::vector<std::array<double, 8>> w(n, std::array<double, 8>{});
    if (settings_.weights == Weights::uniform) {
      for (std::uint32_t j = 0; j < grids_.nj; ++j)
        for (std::uint32_t i = 0; i < grids_.ni; ++i)
          for (const int d : {0, 2, 4, 6}) {
            const int ii = static_cast<int>(i) + kDirection[d][0], jj = static_cast<int>(j) + kDirection[d][1];
            if (ii >= 0 && jj >= 0 && ii < static_cast<int>(grids_.ni) && jj < static_cast<int>(grids_.nj))
              w[grids_.node(i, j)][d] = 1.0;
          }
      return w;
    }
    auto add = [&](const Corner& from, const Corner& to, std::uint32_t i, std::uint32_t j, double value) {
      const std::size_t v = grids_.node(i + from.di, j + from.dj);
      w[v][direction_of(to.di - from.di, to.dj - from.dj)] += value;
    };
    for (std::uint32_t j = 0; j + 1 < grids_.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids_.ni; ++i)
        for (const Piece& piece : pieces_of(g.edge_fault[grids_.node(i, j)], settings_.both_diagonals)) {
          std::array<Vec3, 3> p{};
          for (int k = 0; k < 3; ++k) {
            const auto ci = i + static_cast<std::uint32_t>(piece.c[k].di);
            const auto cj = j + static_cast<std::uint32_t>(piece.c[k].dj);
            p[k] = copy_xyz(g, grids_.node(ci, cj), node_copy(grids_, g, ci, cj, piece.c[k].sector));
          }
          for (int k = 0; k < 3; ++k) {
            const int a = (k + 1) % 3, b = (k + 2) % 3;
            const Vec3 u = minus(p[a], p[k]), v = minus(p[b], p[k]);
            const double area2 = cross_norm(u, v);
            if (!(area2 > 0)) continue;
            if (settings_.weights == Weights::cotangent) {  // ½ cot of the angle at k, on the opposite edge
              const double half_cot = 0.5 * dot(u, v) / area2 * piece.share;
              add(piece.c[a], piece.c[b], i, j, half_cot);
              add(piece.c[b], piece.c[a], i, j, half_cot);
            } else {  // mean value: tan(α/2) / |edge| on both edges leaving k
              const double t = area2 / (std::sqrt(dot(u, u) * dot(v, v)) + dot(u, v)) * piece.share;
              add(piece.c[k], piece.c[a], i, j, t / std::sqrt(dot(u, u)));
              add(piece.c[k], piece.c[b], i, j, t / std::sqrt(dot(v, v)));
            }
          }
        }
    for (auto& row : w)
      for (double& value : row)
        if (value < 0) {
          ++report.negative_weights;
          if (settings_.clamp_negative) value = 0;
        }
    return w;
  }

  // The position of node (i,j)'s neighbour in direction d, on (i,j)'s side of any fault.
  [[nodiscard]] const Vec3& neighbour_xyz(const HorizonGrid& g, std::uint32_t i, std::uint32_t j, int d) const {
    const auto ii = static_cast<std::uint32_t>(static_cast<int>(i) + kDirection[d][0]);
    const auto jj = static_cast<std::uint32_t>(static_cast<int>(j) + kDirection[d][1]);
    // Seen from the neighbour, this node lies in direction d + 4: use a sector next to it.
    const int back = (d + 4) % 8;
    for (const int sector : {back, (back + 7) % 8})
      if (sector_inside(ii, jj, sector)) return copy_xyz(g, grids_.node(ii, jj), node_copy(grids_, g, ii, jj, sector));
    return g.xyz[grids_.node(ii, jj)];
  }

  [[nodiscard]] bool sector_inside(std::uint32_t i, std::uint32_t j, int s) const {
    for (const int d : {s, (s + 1) % 8}) {
      const int ii = static_cast<int>(i) + kDirection[d][0], jj = static_cast<int>(j) + kDirection[d][1];
      if (ii < 0 || jj < 0 || ii >= static_cast<int>(grids_.ni) || jj >= static_cast<int>(grids_.nj)) return false;
    }
    return true;
  }

  Eigen::MatrixXd solve(const Eigen::SparseMatrix<double>& a, const Eigen::MatrixXd& rhs, const Eigen::MatrixXd& x0,
                        bool symmetric, SmoothReport& report) const {
    const double r0 = std::max((rhs - a * x0).norm(), 1e-300);
    Eigen::MatrixXd x = x0;
    if (settings_.solver == Solver::direct) {
      if (symmetric) {
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
        x = ldlt.solve(rhs);
      } else {
        Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
        x = lu.solve(rhs);
      }
    } else if (settings_.solver == Solver::conjugate_gradient) {
      for (int c = 0; c < 2; ++c) {
        if (symmetric) {
          Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                                   Eigen::IncompleteCholesky<double>>
              cg(a);
          cg.setTolerance(settings_.tolerance);
          x.col(c) = cg.solveWithGuess(rhs.col(c), x0.col(c));
          report.iterations += static_cast<std::size_t>(cg.iterations());
        } else {
          Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> bicg(a);
          bicg.setTolerance(settings_.tolerance);
          x.col(c) = bicg.solveWithGuess(rhs.col(c), x0.col(c));
          report.iterations += static_cast<std::size_t>(bicg.iterations());
        }
      }
    } else {  // Gauss-Seidel, stopped on the true residual (max move per sweep stops far too early)
      const Eigen::SparseMatrix<double, Eigen::RowMajor> rows(a);
      for (int sweep = 1; sweep <= settings_.max_sweeps; ++sweep) {
        for (Eigen::Index r = 0; r < rows.outerSize(); ++r) {
          double diagonal = 0;
          std::array<double, 2> sum{rhs(r, 0), rhs(r, 1)};
          for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, r); it; ++it) {
            if (it.col() == r) {
              diagonal = it.value();
              continue;
            }
            sum[0] -= it.value() * x(it.col(), 0);
            sum[1] -= it.value() * x(it.col(), 1);
          }
          x(r, 0) = sum[0] / diagonal;
          x(r, 1) = sum[1] / diagonal;
        }
        ++report.iterations;
        if (sweep % 10 == 0 && (rhs - a * x).norm() <= settings_.tolerance * std::max(rhs.norm(), r0)) break;
      }
    }
    // Relative to the right-hand side: the start may already be close to the solution.
    report.residual = std::max(report.residual, (rhs - a * x).norm() / std::max(rhs.norm(), 1e-300));
    return x;
  }

  // Straight above or below `target`, on the horizon's triangles of the node's own block.
  bool put_back(HorizonGrid& g, std::size_t v, const Vec2& target) const {
    const std::int32_t block = g.block[v];
    const auto where =
        locator_->locate(target, 1e-9, [&](std::size_t t) { return unfolded_.triangle_block[t] == block; });
    if (!where) return false;
    auto l = where->barycentric;
    double sum = 0;
    for (double& value : l) sum += value = std::max(value, 0.0);
    Vec3 x{0, 0, 0};
    Vec2 uv{0, 0};
    for (int k = 0; k < 3; ++k) {
      const double f = l[k] / sum;
      const Vec3& p = unfolded_.xyz[unfolded_.triangle_xyz[where->triangle][k]];
      const Vec2& q = unfolded_.uv[unfolded_.triangles[where->triangle][k]];
      for (int d = 0; d < 3; ++d) x[d] += f * p[d];
      uv[0] += f * q[0];
      uv[1] += f * q[1];
    }
    g.xyz[v] = x;
    g.uv[v] = uv;
    return true;
  }

  // Every whole quad still convex in plan.
  [[nodiscard]] bool unfolded_quads(const HorizonGrid& g) const {
    for (std::uint32_t j = 0; j + 1 < grids_.nj; ++j)
      for (std::uint32_t i = 0; i + 1 < grids_.ni; ++i) {
        const auto& walls = g.edge_fault[grids_.node(i, j)];
        if (walls[kDiagonal] >= 0 || walls[kAntiDiagonal] >= 0) continue;
        const std::array<std::pair<std::uint32_t, std::uint32_t>, 4> at{
            {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
        std::array<Vec3, 4> p{};
        for (int k = 0; k < 4; ++k)
          p[k] = copy_xyz(g, grids_.node(at[k].first, at[k].second),
                          node_copy(grids_, g, at[k].first, at[k].second, 2 * k));
        for (int k = 0; k < 4; ++k) {
          const Vec3& o = p[k];
          const Vec3& a = p[(k + 1) % 4];
          const Vec3& b = p[(k + 3) % 4];
          if (!((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]) > 0)) return false;
        }
      }
    return true;
  }

  const GridStack& grids_;
  const UnfoldedHorizon& unfolded_;
  const SmoothSettings& settings_;
  UnfoldedHorizon plan_;  // the horizon's own triangles seen from above
  std::unique_ptr<mapping::TriangleLocator> locator_;
};

}  // namespace

GridStack smooth_laplacian(const GridStack& grids, const SmoothSettings& settings, SmoothReport& report) {
  GridStack out = grids;
  const std::size_t nh = out.horizons.size();
  std::vector<SmoothReport> reports(nh);
  const std::size_t workers = std::clamp<std::size_t>(static_cast<std::size_t>(settings.threads), 1, nh);
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> failure(workers);
  for (std::size_t t = 0; t < workers; ++t)
    pool.emplace_back([&, t] {
      try {
        for (std::size_t h = t; h < nh; h += workers) {
          HorizonSmoother smoother(out, grids.unfolded->horizons[h], settings);
          reports[h] = smoother.run(out.horizons[h]);
        }
      } catch (...) {
        failure[t] = std::current_exception();
      }
    });
  for (auto& thread : pool) thread.join();
  for (const auto& f : failure)
    if (f) std::rethrow_exception(f);
  for (const auto& r : reports) {  // merged in horizon order: the same whatever the thread count
    report.moved += r.moved;
    report.negative_weights += r.negative_weights;
    report.kept += r.kept;
    report.backtracks += r.backtracks;
    report.iterations += r.iterations;
    report.residual = std::max(report.residual, r.residual);
  }
  return out;
}

}  // namespace basinmesh::smoothing
