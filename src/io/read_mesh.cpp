#include "hexcmap/io/read_mesh.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "hexcmap/io/input_error.h"
#include "hexcmap/io/medit.h"
#include "hexcmap/io/vtk.h"
#include "text_scanner.h"

namespace hexcmap::io {
namespace {

enum class Format { medit, vtk, unknown };

Format format_of(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (detail::iequals(ext, ".mesh")) return Format::medit;
  if (detail::iequals(ext, ".vtk")) return Format::vtk;
  return Format::unknown;
}

// The whole file in memory: the parsers scan bytes, never a stream.  A
// regular file is mapped (MAP_POPULATE): on the target VM first-touch faults
// on fresh heap pages cost more than parsing, and the page cache is already
// there.  Other files (pipes, /dev/stdin) are read into a growing buffer.
class File_bytes {
 public:
  explicit File_bytes(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Input_error(path, 0, std::string("cannot open: ") + std::strerror(errno));
    struct Closer {
      int fd;
      ~Closer() { ::close(fd); }
    } closer{fd};

    struct stat st {};
    if (::fstat(fd, &st) != 0)
      throw Input_error(path, 0, std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw Input_error(path, 0, "cannot open: is a directory");
    if (S_ISREG(st.st_mode)) {
      if (st.st_size == 0) return;  // mmap rejects length 0; "empty file" follows
      const auto size = static_cast<std::size_t>(st.st_size);
      void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p != MAP_FAILED) {
        map_ = p;
        size_ = size;
        return;
      }
    }
    read_all(path, fd);
  }
  ~File_bytes() {
    if (map_) ::munmap(map_, size_);
  }
  File_bytes(const File_bytes&) = delete;
  File_bytes& operator=(const File_bytes&) = delete;

  std::string_view view() const {
    return map_ ? std::string_view(static_cast<const char*>(map_), size_) : std::string_view(data_);
  }

 private:
  void read_all(const std::string& path, int fd) {
    data_.resize(1 << 16);
    std::size_t filled = 0;
    for (;;) {
      if (filled == data_.size()) data_.resize(2 * data_.size());
      const ssize_t n = ::read(fd, data_.data() + filled, data_.size() - filled);
      if (n == 0) break;
      if (n < 0) {
        if (errno == EINTR) continue;
        throw Input_error(path, 0, std::string("cannot read: ") + std::strerror(errno));
      }
      filled += static_cast<std::size_t>(n);
    }
    data_.resize(filled);
  }

  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string data_;
};

}  // namespace

Hex_mesh read_mesh(const std::string& path, Read_report* report) {
  const Format format = format_of(path);
  if (format == Format::unknown)
    throw Input_error(path, 0, "unknown format (expected a .mesh or .vtk file)");
  const File_bytes file(path);
  const std::string_view data = file.view();
  if (data.empty()) throw Input_error(path, 0, "empty file");
  return format == Format::medit ? parse_medit(data, path, report) : parse_vtk(data, path, report);
}

void write_mesh(const std::string& path, const Hex_mesh& mesh) {
  switch (format_of(path)) {
    case Format::medit:
      return write_medit(path, mesh);
    case Format::vtk:
      return write_vtk(path, mesh);
    case Format::unknown:
      break;
  }
  throw std::runtime_error("cannot write '" + path +
                           "': unknown format (expected a .mesh or .vtk file)");
}

}  // namespace hexcmap::io
