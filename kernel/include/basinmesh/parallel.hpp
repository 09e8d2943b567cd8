#pragma once
// Work split over threads so that the result does not depend on their number: item i is run by
// worker i % workers, each worker in increasing order, and what one item writes is its own. On
// failure a worker stops; the failure of the lowest item is rethrown, the one a serial run meets first.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

namespace basinmesh {

template <class Work>
void parallel_for(std::size_t count, int threads, const Work& work) {
  const std::size_t workers =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), 1, std::max<std::size_t>(count, 1));
  std::vector<std::exception_ptr> failure(workers);
  std::vector<std::size_t> failed_at(workers, std::numeric_limits<std::size_t>::max());
  auto run = [&](std::size_t t) {
    for (std::size_t i = t; i < count; i += workers) try {
        work(i);
      } catch (...) {
        failure[t] = std::current_exception();
        failed_at[t] = i;
        return;
      }
  };
  if (workers == 1) {
    run(0);
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < workers; ++t) pool.emplace_back(run, t);
    for (auto& thread : pool) thread.join();
  }
  const auto first = std::min_element(failed_at.begin(), failed_at.end()) - failed_at.begin();
  if (failure[static_cast<std::size_t>(first)]) std::rethrow_exception(failure[static_cast<std::size_t>(first)]);
}

}  // namespace basinmesh
