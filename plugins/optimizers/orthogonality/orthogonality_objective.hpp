#pragma once
// The orthogonality of one horizon grid as a smooth objective (seed 000 §2.1's measure, seed 001's
// optimisation): over every corner of every whole quad that a free node touches, the squared
// cosine of the corner's angle in 3D, plus a pull of every free node towards where it started,
//   J(z) = sum_corners cos^2(theta)  +  stiffness * sum_free |xy - xy_start|^2 / h^2,
// h the grid's mean edge length in plan. The variables z are the free nodes' plan positions; a free
// node's height follows the plane of the horizon triangle under it (linearise: the optimizer
// lands the nodes on the horizon between rounds), so the angles are those of the 3D grid, which
// is what analyzers.quality measures. J is +infinity where a quad, or a triangle of a quad a fault
// cuts along its diagonal, would fold in plan: a descent never leaves a folded cell.
// The pull keeps the columns the aligner and the smoother made vertical from drifting apart.
#include <basinmesh/data/grid_stack.hpp>

#include <cstdint>
#include <vector>

namespace basinmesh::optimization {

class OrthogonalityObjective {
 public:
  // free[v]: grid node v may move; its position now is where the pull pulls it back to.
  OrthogonalityObjective(const GridStack& grids, const HorizonGrid& g, const std::vector<std::uint8_t>& free,
                         double stiffness, double exponent);

  // The free nodes, in variable order (variable 2k, 2k+1 are node k's plan x and y).
  [[nodiscard]] const std::vector<std::size_t>& nodes() const { return nodes_; }
  // Node k's height is base z + slope . (xy - base xy) until the next call.
  void linearise(std::size_t k, const Vec3& base, const Vec2& slope);
  [[nodiscard]] std::vector<double> variables() const;  // the linearisation points
  // A first descent step: the squared mean edge length (the gradient scales as 1/h).
  [[nodiscard]] double step_scale() const { return h_ * h_; }

  [[nodiscard]] double value(const std::vector<double>& z) const;
  double gradient(const std::vector<double>& z, std::vector<double>& g) const;
  // The cosine part alone at z (what the pull does not count), for the report.
  [[nodiscard]] double corner_sum(const std::vector<double>& z) const;

 private:
  struct Corner {
    std::int32_t var = -1;  // free node number, or -1: fixed at `fixed`
    Vec3 fixed{};
  };
  struct Quad {
    std::array<Corner, 4> c;  // counter-clockwise
  };
  struct Triangle {
    std::array<Corner, 3> c;
  };
  [[nodiscard]] Vec3 at(const Corner& c, const std::vector<double>& z) const;
  [[nodiscard]] bool folded(const std::vector<double>& z) const;

  std::vector<std::size_t> nodes_;
  std::vector<Vec3> base_;
  std::vector<Vec2> slope_, start_;
  std::vector<Quad> quads_;
  std::vector<Triangle> triangles_;  // checked for folds only
  double h_ = 1;                     // mean edge length in plan
  double pull_ = 0;                  // stiffness / h^2
  double exponent_ = 1;              // each corner's term is (cos^2)^exponent
};

}  // namespace basinmesh::optimization
