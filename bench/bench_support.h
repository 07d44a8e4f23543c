// Shared by the benchmark programs.
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>

namespace hexcmap::bench {

/// The best wall time of `runs` calls of f, in seconds.
inline double best_of(int runs, const std::function<void()>& f) {
  double best = 1e300;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace hexcmap::bench
