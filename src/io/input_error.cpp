#include "hexcmap/io/input_error.h"

#include <utility>

namespace hexcmap::io {
namespace {

std::string compose(const std::string& file, std::size_t line, const std::string& message) {
  // Appends only: GCC 12 warns falsely (-Wrestrict, PR 105329) on ":" + str.
  std::string s = file;
  if (line != 0) {
    s += ':';
    s += std::to_string(line);
  }
  s += ": ";
  s += message;
  return s;
}

}  // namespace

Input_error::Input_error(std::string file, std::size_t line, std::string message)
    : std::runtime_error(compose(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(std::move(message)) {}

}  // namespace hexcmap::io
