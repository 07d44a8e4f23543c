#include "hexcmap/io/read_mesh.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <new>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "hexcmap/io/atomic_file.h"
#include "hexcmap/io/input_error.h"
#include "hexcmap/io/medit.h"
#include "hexcmap/io/output_path.h"
#include "hexcmap/io/vtk.h"
#include "text_scanner.h"

namespace hexcmap::io {
namespace {


// Checks the first bytes of a file for the format's signature.
using Start_check = void (*)(std::string_view start, const std::string& name);

// The whole file in memory: the parsers scan bytes, never a stream.  A
// regular file is mapped (MAP_POPULATE): on the target VM first-touch faults
// on fresh heap pages cost more than parsing, and the page cache is already
// there.  Other files (pipes, /dev/stdin, devices) are read into a growing
// buffer, their first chunk checked by `check_start` before reading on, and
// never more than `max_bytes`.
class File_bytes {
 public:
  File_bytes(const std::string& path, std::uint64_t max_bytes, Start_check check_start) {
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
      if (size > max_bytes) throw too_large(path, max_bytes, "the file has " + std::to_string(size) + " bytes");
      void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p != MAP_FAILED) {
        map_ = p;
        size_ = size;
        return;
      }
    }
    read_all(path, fd, max_bytes, check_start);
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
  static Input_error too_large(const std::string& path, std::uint64_t max_bytes, const std::string& what) {
    return Input_error(path, 0,
                       what + ", more than the reader's limit of " + std::to_string(max_bytes) +
                           " bytes (Read_limits::max_bytes, --max-input-mib)");
  }

  void read_all(const std::string& path, int fd, std::uint64_t max_bytes, Start_check check_start) {
    constexpr std::size_t first_chunk = 1 << 16;
    data_.resize(first_chunk);
    std::size_t filled = 0;
    bool checked = false;
    for (;;) {
      if (filled == data_.size()) {
        if (filled > max_bytes) throw too_large(path, max_bytes, "the stream gave " + std::to_string(filled) + " bytes");
        data_.resize(std::min<std::uint64_t>(2 * data_.size(), max_bytes + 1));
      }
      const ssize_t n = ::read(fd, data_.data() + filled, data_.size() - filled);
      if (n == 0) break;
      if (n < 0) {
        if (errno == EINTR) continue;
        throw Input_error(path, 0, std::string("cannot read: ") + std::strerror(errno));
      }
      filled += static_cast<std::size_t>(n);
      if (!checked && filled >= first_chunk) {  // fail fast on /dev/zero, /dev/urandom, binary data
        check_start(std::string_view(data_.data(), filled), path);
        checked = true;
      }
    }
    if (filled > max_bytes) throw too_large(path, max_bytes, "the stream gave " + std::to_string(filled) + " bytes");
    data_.resize(filled);
  }

  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string data_;
};

}  // namespace

Hex_mesh read_mesh(const std::string& path, Read_report* report, const Read_limits& limits) {
  const std::optional<Mesh_format> format = format_from_extension(path);
  if (!format) throw Input_error(path, 0, "unknown format (expected a .mesh or .vtk file)");
  try {
    const File_bytes file(path, limits.max_bytes, format == Mesh_format::medit ? check_medit_start : check_vtk_start);
    const std::string_view data = file.view();
    if (data.empty()) throw Input_error(path, 0, "empty file");
    return format == Mesh_format::medit ? parse_medit(data, path, report, limits)
                                   : parse_vtk(data, path, report, limits);
  } catch (const std::bad_alloc&) {
    throw Input_error(path, 0,
                      "out of memory while reading (lower Read_limits::max_bytes / --max-input-mib to fail "
                      "sooner, or give the process more memory)");
  }
}

void write_mesh(const std::string& path, const Hex_mesh& mesh) {
  if (const std::optional<Mesh_format> format = format_from_extension(path))
    return *format == Mesh_format::medit ? write_medit(path, mesh) : write_vtk(path, mesh);
  throw Output_error("cannot write '" + path +
                           "': unknown format (expected a .mesh or .vtk file)");
}

}  // namespace hexcmap::io
