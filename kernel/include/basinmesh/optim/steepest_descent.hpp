#pragma once
// Steepest descent with the Armijo step-size rule (seed 001, algorithm 1 without the mesh
// refinement loop): from z, w = grad J(z), try z - rho w and accept when
//   J(z - rho w) - J(z) < -alpha rho |w|^2,
// halving rho until it holds. An objective returns +infinity where z is not admissible (a folded
// quad, say), so a step that leaves the admissible set is halved like any other. After a step
// accepted at the first try rho doubles, so the step does not stay shorter than it needs to be
// (the role of the seed's lower bound beta). Every accepted step lowers J: the result is never
// worse than the start.
//
// The objective is any type with
//   double value(const std::vector<double>& z);                            // +inf: not admissible
//   double gradient(const std::vector<double>& z, std::vector<double>& g);  // J(z), and g = grad J(z)
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace basinmesh::optim {

struct DescentSettings {
  int max_iterations = 200;
  double alpha = 1e-4;              // sufficient decrease
  double relative_decrease = 1e-6;  // stop when an iteration lowers J by less than this share of J
  int max_halvings = 40;            // of one step
};

struct DescentResult {
  int iterations = 0;  // accepted steps
  int halvings = 0;    // over all steps
  double initial = 0, final = 0;
  double step = 0;  // where the next step would start, a good start for the next call
};

template <class Objective>
DescentResult steepest_descent(Objective& objective, std::vector<double>& z, double rho,
                               const DescentSettings& settings = {}) {
  DescentResult result;
  std::vector<double> g(z.size()), trial(z.size());
  double j = objective.gradient(z, g);
  result.initial = result.final = j;
  if (!std::isfinite(j)) return result;
  for (int it = 0; it < settings.max_iterations; ++it) {
    double gg = 0;
    for (const double x : g) gg += x * x;
    if (gg == 0) break;
    bool accepted = false;
    for (int h = 0; h <= settings.max_halvings; ++h, rho *= 0.5) {
      for (std::size_t k = 0; k < z.size(); ++k) trial[k] = z[k] - rho * g[k];
      const double jt = objective.value(trial);
      if (jt - j < -settings.alpha * rho * gg) {
        accepted = true;
        result.halvings += h;
        if (h == 0) rho *= 2;  // the next step starts longer (break skips the loop's halving)
        break;
      }
    }
    if (!accepted) break;  // no step length lowers J: a stationary point, up to rounding
    z.swap(trial);
    const double previous = j;
    j = objective.gradient(z, g);
    ++result.iterations;
    result.step = rho;
    if (previous - j < settings.relative_decrease * std::abs(previous)) break;
  }
  result.final = j;
  return result;
}

}  // namespace basinmesh::optim
