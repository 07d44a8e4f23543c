// hexcmap/cmap/build_error.h -- the error of a hex mesh that cannot be held
// as a manifold 3-map (no CGAL in this header).
#pragma once

#include <stdexcept>

namespace hexcmap {

/// what() names the elements (zero-based hex and vertex ids, in file order)
/// and what is wrong with them.
class Build_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hexcmap
