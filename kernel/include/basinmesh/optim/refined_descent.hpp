#pragma once
// Steepest descent with mesh refinement and an N-inexact gradient (Pironneau, algorithm 1;
// docs/REFERENCES.md). On a discretisation of size h, from z, w = grad_h^N J_h(z): while |w| > epsilon h,
// find rho with
//   -beta rho |w|^2 < J_h(z - rho w) - J_h(z) < -alpha rho |w|^2
// (enough decrease, and not so much that a longer step would do better) and step; when no rho does, the
// gradient is not accurate enough: N := N + K and w again. Once |w| <= epsilon h the discretisation is
// refined, h := h / 2, the shape carried over, N := N(h). A trial where J is +infinity (an inverted
// element) is refused like a rise, never accepted: every accepted step lowers J_h.
//
// The problem is any type with
//   double value(const std::vector<double>& z);                                  // J_h(z); +inf: not admissible
//   double gradient(const std::vector<double>& z, int n, std::vector<double>& w);  // J_h(z), w = grad^n J_h(z)
//   void refine(std::vector<double>& z);  // h := h / 2: z carried onto the finer discretisation (it may grow)
//   int accuracy(double h);               // N(h), the gradient's accuracy a level starts with
//
// Defaults: alpha = 1e-4, the sufficient decrease every Armijo line search uses (Mesquite's
// FeasibleNewton too); beta = 0.9 keeps a step at least a tenth of the exact line minimum on a quadratic,
// so the descent does not crawl; a rise or an inadmissible trial shrinks rho by 0.25 (Mesquite's factor on
// an invalid trial: an inverted element is usually far past the admissible step), too little a decrease
// by 0.5, too much grows it by 2; epsilon and K belong to the problem (the gradient's scale, how fast its
// accuracy improves), 1 by default.
#include <cmath>
#include <cstddef>
#include <vector>

namespace basinmesh::optim {

struct RefinedDescentSettings {
  double h = 1;           // the first (coarsest) discretisation's size
  double h_min = 1;       // refined while h > h_min
  double epsilon = 1;     // a level is done when |w| <= epsilon h
  double alpha = 1e-4;    // enough decrease
  double beta = 0.9;      // not too much (alpha < beta < 1)
  int k = 1;              // N := N + K when no step length works
  int max_accuracy = 64;  // N past which the descent gives up on a level
  int max_trials = 40;    // step lengths tried per step
  int max_steps = 1000;   // per level
  double rho = 1;         // the first step length tried
};

struct RefinedDescentLevel {
  double h = 0;
  int steps = 0;           // accepted
  int raises = 0;          // N := N + K
  int gradients = 0;       // evaluations at this level
  int accuracy = 0;        // N at the end
  double value = 0;        // J_h at the end
  double gradient = 0;     // |w| at the end
  bool converged = false;  // |w| <= epsilon h (else max_steps or max_accuracy stopped it)
};

struct RefinedDescentResult {
  std::vector<RefinedDescentLevel> levels;
};

template <class Problem>
RefinedDescentResult refined_descent(Problem& problem, std::vector<double>& z, const RefinedDescentSettings& s = {}) {
  RefinedDescentResult result;
  double rho = s.rho;
  for (double h = s.h;; h /= 2) {
    RefinedDescentLevel level;
    level.h = h;
    int n = problem.accuracy(h);
    std::vector<double> w(z.size()), trial(z.size());
    double j = problem.gradient(z, n, w);
    ++level.gradients;
    auto norm2 = [&] {
      double gg = 0;
      for (const double x : w) gg += x * x;
      return gg;
    };
    double gg = norm2();
    while (std::isfinite(j) && std::sqrt(gg) > s.epsilon * h && level.steps < s.max_steps) {
      bool success = false;
      const double first = rho;  // where a failed search leaves rho: it shrank or grew for nothing
      for (int t = 0; t < s.max_trials && !success; ++t) {
        for (std::size_t i = 0; i < z.size(); ++i) trial[i] = z[i] - rho * w[i];
        const double change = problem.value(trial) - j;
        if (!std::isfinite(change) || change >= 0)
          rho *= 0.25;
        else if (change >= -s.alpha * rho * gg)
          rho *= 0.5;
        else if (change <= -s.beta * rho * gg)
          rho *= 2;
        else
          success = true;
      }
      if (success) {
        z.swap(trial);
        ++level.steps;
      } else if (n + s.k <= s.max_accuracy) {
        n += s.k;  // no step length works: the gradient is too inexact to descend along
        ++level.raises;
        rho = first;
      } else {
        break;
      }
      j = problem.gradient(z, n, w);
      ++level.gradients;
      gg = norm2();
    }
    level.accuracy = n;
    level.value = j;
    level.gradient = std::sqrt(gg);
    level.converged = std::isfinite(j) && level.gradient <= s.epsilon * h;
    result.levels.push_back(level);
    if (!(h / 2 >= s.h_min)) return result;
    problem.refine(z);
  }
}

}  // namespace basinmesh::optim
