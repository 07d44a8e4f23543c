// hexcmap/cmap/internal_error.h -- the error of an input hexcmap accepted
// but could not process: a limitation or a bug of hexcmap, never the input's
// fault (no CGAL in this header).
#pragma once

#include <stdexcept>

namespace hexcmap {

/// Thrown where a result cannot be made from an input that passed the input
/// checks (Build_error, io::Input_error are the input's faults).  what()
/// says which stage and why.
class Internal_error : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace hexcmap
