#include "hexcmap/io/output_path.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "text_scanner.h"

namespace hexcmap::io {

namespace fs = std::filesystem;

std::optional<Mesh_format> format_from_extension(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (detail::iequals(ext, ".mesh")) return Mesh_format::medit;
  if (detail::iequals(ext, ".vtk")) return Mesh_format::vtk;
  return std::nullopt;
}

std::string written_path(const std::string& path) {
  fs::path p(path);
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) break;
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  return p.string();
}

std::string output_problem(const std::string& path) {
  if (!format_from_extension(path)) return "unknown format (the name must end in .mesh or .vtk)";
  std::error_code ec;
  const fs::path p = written_path(path);
  if (fs::is_directory(p, ec)) return "is a directory";
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  // (std::string(a) += b: GCC 12 warns falsely on "literal" + string here.)
  if (!fs::exists(dir, ec)) return (std::string("no such directory '") += dir.string()) += "'";
  if (!fs::is_directory(dir, ec)) return (std::string("'") += dir.string()) += "' is not a directory";
  static std::atomic<unsigned long> counter{0};
  const std::string probe =
      (dir / (".hexcmap-probe." + std::to_string(::getpid()) + "." + std::to_string(counter++))).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return {};
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  const fs::path ca = fs::weakly_canonical(a, ec), cb = fs::weakly_canonical(b, ec);
  return !ec && ca == cb;
}

}  // namespace hexcmap::io
