// libFuzzer target: parse_medit on arbitrary bytes.  Input_error is the only
// acceptable failure; any other exception, crash, sanitizer report, or a
// result that breaks the Hex_mesh invariant is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "check_mesh.h"
#include "hexcmap/io/input_error.h"
#include "hexcmap/io/medit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    hexcmap::io::Read_report report;
    const hexcmap::Hex_mesh mesh = hexcmap::io::parse_medit(bytes, "fuzz-input", &report);
    hexcmap::fuzz::check_mesh(mesh, report);
  } catch (const hexcmap::io::Input_error&) {
  }
  return 0;
}
