#pragma once
// Horizon h of `count` run by worker h % threads: the stages that move grid nodes work on each
// horizon alone, so the result does not depend on the thread count. The first failure is rethrown.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace basinmesh::smoothing {

template <class Work>
void parallel_horizons(std::size_t count, int threads, const Work& work) {
  const std::size_t workers =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(count, 1));
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> failure(workers);
  for (std::size_t t = 0; t < workers; ++t)
    pool.emplace_back([&, t] {
      try {
        for (std::size_t h = t; h < count; h += workers) work(h);
      } catch (...) {
        failure[t] = std::current_exception();
      }
    });
  for (auto& thread : pool) thread.join();
  for (const auto& f : failure)
    if (f) std::rethrow_exception(f);
}

}  // namespace basinmesh::smoothing
