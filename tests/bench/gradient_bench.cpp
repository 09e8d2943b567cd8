// One gradient by forward-mode AD, ours (Dual<N>) and Eigen's AutoDiffScalar (fixed-size derivatives),
// of f(x) = sum_i sqrt((x_{i+1} - x_i)^2 + 1) + sum_i [100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2], n variables:
// BM_Gradient/basinmesh/N and BM_Gradient/eigen/N for N = 10, 50, 200.
#include <basinmesh/optim/dual.hpp>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuse-after-free"  // GCC 12 in Eigen's aligned_free, a false positive
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#pragma GCC diagnostic pop

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <string>

namespace {

template <class T>
T chain_and_rosenbrock(const T* x, int n) {
  using std::sqrt;
  T f(0.0);
  for (int i = 0; i + 1 < n; ++i) {
    const T step = x[i + 1] - x[i];
    const T bend = x[i + 1] - x[i] * x[i];
    const T off = 1.0 - x[i];
    f += sqrt(step * step + 1.0) + 100.0 * bend * bend + off * off;
  }
  return f;
}

double start(int i) { return 0.1 * i - 1.0; }

template <int N>
void ours(benchmark::State& state) {
  using D = basinmesh::optim::Dual<N>;
  std::array<D, N> x;
  for (int i = 0; i < N; ++i) x[static_cast<std::size_t>(i)] = D::variable(start(i), i);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    const D f = chain_and_rosenbrock(x.data(), N);
    benchmark::DoNotOptimize(f);
  }
}

template <int N>
void eigen(benchmark::State& state) {
  using E = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
  std::array<E, N> x;
  for (int i = 0; i < N; ++i) x[static_cast<std::size_t>(i)] = E(start(i), N, i);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    const E f = chain_and_rosenbrock(x.data(), N);
    benchmark::DoNotOptimize(f);
  }
}

template <int N>
void add() {
  benchmark::RegisterBenchmark(("BM_Gradient/basinmesh/" + std::to_string(N)).c_str(), ours<N>)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark(("BM_Gradient/eigen/" + std::to_string(N)).c_str(), eigen<N>)
      ->Unit(benchmark::kMicrosecond);
}

const bool registered = [] {
  add<10>();
  add<50>();
  add<200>();
  return true;
}();

}  // namespace
