// Private to the io module: the checks and repairs both readers apply to the
// arrays they parsed, so that every reader ends with the Hex_mesh invariant.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/io/read_report.h"

namespace hexcmap::io::detail {

/// Where a hex sits in its file, for messages: its number as the file counts
/// (MEDIT one-based, VTK cell id) and its line (0 if unknown, e.g. binary).
struct Hex_location {
  std::uint64_t number = 0;
  std::size_t line = 0;
};
/// Called only when an error is about to be thrown, so it may rescan the file.
using Hex_locator = std::function<Hex_location(std::size_t hex_index)>;

/// The largest coordinate magnitude the readers accept.  The geometry code
/// forms products of up to eight lengths (squared volumes, squared areas of
/// cross products); (2 * 1e30)^8 stays far below DBL_MAX, and no published
/// mesh comes near it.
inline constexpr double max_coordinate = 1e30;

/// Checks that every hex id is < points.size() and that no hex repeats a
/// vertex, then drops the vertices no hex uses (keeping the order of the
/// others and renumbering the hexes), reporting them.
/// \param id_base  added to zero-based vertex ids in messages (1 for MEDIT).
/// Also checks that no used vertex has a coordinate beyond +-max_coordinate.
/// \pre !mesh.hexes.empty()
/// \post the Hex_mesh invariant holds, except finiteness, which the parsers check.
/// \throws Input_error "FILE[:LINE]: hex N: ..." naming the hex and the vertex.
void finish_mesh(Hex_mesh& mesh, const std::string& name, unsigned id_base,
                 const Hex_locator& locate, Read_report& report);

/// Formats a double for a message ("nan", "-inf", "0.5").
std::string number_text(double v);

}  // namespace hexcmap::io::detail
