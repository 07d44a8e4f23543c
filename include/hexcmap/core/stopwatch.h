// hexcmap/core/stopwatch.h -- wall time since a point of the steady clock,
// for the seconds the reports give (header only).
#pragma once

#include <chrono>

namespace hexcmap {

/// Seconds of wall time since `t`.
inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace hexcmap
