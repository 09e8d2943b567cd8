#include "stencil_matrix.hpp"

#include <Eigen/SparseCholesky>

#include <cstdint>

namespace basinmesh::smoothing {

StencilMatrix stencil_matrix(const GridStencil& st) {
  std::vector<std::int64_t> unknown(st.size(), -1);
  StencilMatrix out;
  for (std::size_t v = 0; v < st.size(); ++v)
    if (st.free[v]) {
      unknown[v] = static_cast<std::int64_t>(out.node.size());
      out.node.push_back(v);
    }
  const auto n = static_cast<Eigen::Index>(out.node.size());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(out.node.size() * 9);
  for (Eigen::Index u = 0; u < n; ++u) {
    const std::size_t v = out.node[static_cast<std::size_t>(u)];
    for (int d = 0; d < 8; ++d)
      if (const double value = st.a[v][1 + d]; value != 0)
        entries.emplace_back(u, unknown[v + static_cast<std::size_t>(st.offset(d))], value);
    entries.emplace_back(u, u, st.a[v][0]);
  }
  out.a.resize(n, n);
  out.a.setFromTriplets(entries.begin(), entries.end());
  return out;
}

bool solve_ldlt(const GridStencil& stencil, const GridField& b, GridField& x) {
  const StencilMatrix m = stencil_matrix(stencil);
  Eigen::MatrixXd rhs(static_cast<Eigen::Index>(m.node.size()), 2);
  for (std::size_t u = 0; u < m.node.size(); ++u)
    for (int c = 0; c < 2; ++c) rhs(static_cast<Eigen::Index>(u), c) = b[m.node[u]][c];
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(m.a);
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::MatrixXd solution = ldlt.solve(rhs);
  for (std::size_t u = 0; u < m.node.size(); ++u)
    for (int c = 0; c < 2; ++c) x[m.node[u]][c] = solution(static_cast<Eigen::Index>(u), c);
  return true;
}

}  // namespace basinmesh::smoothing
