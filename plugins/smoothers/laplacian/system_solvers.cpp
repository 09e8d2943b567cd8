// The linear solvers of smoothers.laplacian, all on the same HorizonSystem: sparse direct
// (CHOLMOD supernodal Cholesky, or Eigen's simplicial LDLT; LU when not symmetric),
// Gauss-Seidel (the paper's, on the stencil), incomplete-Cholesky CG and the structured multigrid.
#include "horizon_system.hpp"
#include "stencil_matrix.hpp"
#include "structured_multigrid.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>

namespace basinmesh::smoothing {
namespace {

// The free rows of the stencil as a sparse matrix over the unknowns (stencil_matrix.hpp), with the
// right-hand side and the start in the same numbering.
struct SparseSystem {
  Eigen::SparseMatrix<double> a;
  Eigen::MatrixXd rhs, x0;
  std::vector<std::size_t> node;  // stencil index of every unknown
};

SparseSystem sparse_system(const HorizonSystem& s) {
  StencilMatrix m = stencil_matrix(s.stencil);
  SparseSystem out;
  out.a.swap(m.a);  // Eigen 3.4's sparse matrix has no move constructor
  out.node = std::move(m.node);
  const auto n = static_cast<Eigen::Index>(out.node.size());
  out.rhs.resize(n, 2);
  out.x0.resize(n, 2);
  for (Eigen::Index u = 0; u < n; ++u)
    for (int c = 0; c < 2; ++c) {
      out.rhs(u, c) = s.rhs[out.node[static_cast<std::size_t>(u)]][c];
      out.x0(u, c) = s.start[out.node[static_cast<std::size_t>(u)]][c];
    }
  return out;
}

Eigen::MatrixXd simplicial_ldlt(const Eigen::SparseMatrix<double>& a, const Eigen::MatrixXd& rhs) {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
  return ldlt.solve(rhs);
}

// The paper's Gauss-Seidel, on the stencil itself (the sweep basinmesh_bench's BM_Sweep times),
// stopped on the true residual: the largest move per sweep stops far too early (the smoothest error
// mode moves little per sweep long before it is gone).
GridField gauss_seidel(const HorizonSystem& s, const SmoothSettings& settings, SmoothReport& report) {
  const auto norm = [](const Pair& squares) { return std::sqrt(squares[0] + squares[1]); };
  GridField x = s.start, r = s.stencil.field();
  const double b = norm(squared_norms(s.stencil, s.rhs));
  const double bound = settings.tolerance * std::max(b, norm(residual(s.stencil, s.rhs, x, r)));
  for (int sweep = 1; sweep <= settings.max_sweeps; ++sweep) {
    gauss_seidel_sweep(s.stencil, s.rhs, x);
    ++report.iterations;
    if (sweep % 10 == 0 && norm(residual(s.stencil, s.rhs, x, r)) <= bound) break;
  }
  // Relative to the right-hand side: the start may already be close to the solution.
  report.residual = std::max(report.residual, norm(residual(s.stencil, s.rhs, x, r)) / std::max(b, 1e-300));
  return x;
}

Eigen::MatrixXd sparse_solve(const SparseSystem& s, const HorizonSystem& system, const SmoothSettings& settings,
                             SmoothReport& report) {
  const auto& a = s.a;
  const auto& rhs = s.rhs;
  const auto& x0 = s.x0;
  Eigen::MatrixXd x = x0;
  if (settings.solver == Solver::direct || settings.solver == Solver::eigen_ldlt) {
    if (!system.symmetric) {
      Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(a);
      x = lu.solve(rhs);
    } else if (settings.solver == Solver::eigen_ldlt) {
      x = simplicial_ldlt(a, rhs);
    } else {
      Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt(a);
      // Not positive definite (unclamped negative weights can do that): LDLT as before.
      x = llt.info() == Eigen::Success ? Eigen::MatrixXd(llt.solve(rhs)) : simplicial_ldlt(a, rhs);
    }
  } else if (settings.solver == Solver::conjugate_gradient) {
    for (int c = 0; c < 2; ++c) {
      if (system.symmetric) {
        Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                                 Eigen::IncompleteCholesky<double>>
            cg(a);
        cg.setTolerance(settings.tolerance);
        x.col(c) = cg.solveWithGuess(rhs.col(c), x0.col(c));
        report.iterations += static_cast<std::size_t>(cg.iterations());
      } else {
        Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> bicg(a);
        bicg.setTolerance(settings.tolerance);
        x.col(c) = bicg.solveWithGuess(rhs.col(c), x0.col(c));
        report.iterations += static_cast<std::size_t>(bicg.iterations());
      }
    }
  }
  // Relative to the right-hand side: the start may already be close to the solution.
  report.residual = std::max(report.residual, (rhs - a * x).norm() / std::max(rhs.norm(), 1e-300));
  return x;
}

}  // namespace

GridField solve_system(const HorizonSystem& system, const SmoothSettings& settings, SmoothReport& report) {
  GridField x = system.start;
  if (system.unknowns == 0) return x;
  if (settings.solver == Solver::gauss_seidel) return gauss_seidel(system, settings, report);
  if (settings.solver == Solver::multigrid) {
    MultigridSettings mg;
    mg.tolerance = settings.tolerance;
    mg.symmetric = system.symmetric;
    const MultigridResult result = solve_multigrid(system.stencil, system.rhs, x, mg);
    report.iterations += result.iterations;
    if (result.converged) {
      report.residual = std::max(report.residual, result.residual);
      return x;
    }
    ++report.fallbacks;  // a fixed-node pattern it cannot handle: the direct solve always can
    x = system.start;
  }
  SmoothSettings direct = settings;
  if (settings.solver == Solver::multigrid) direct.solver = Solver::direct;
  const SparseSystem s = sparse_system(system);
  const Eigen::MatrixXd solution = sparse_solve(s, system, direct, report);
  for (std::size_t u = 0; u < s.node.size(); ++u)
    for (int c = 0; c < 2; ++c) x[s.node[u]][c] = solution(static_cast<Eigen::Index>(u), c);
  return x;
}

}  // namespace basinmesh::smoothing
