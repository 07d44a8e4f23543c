// Legacy VTK (.vtk) UNSTRUCTURED_GRID reader and writer.
#include "hexcmap/io/vtk.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>

#include "finish_mesh.h"
#include "hexcmap/io/atomic_file.h"
#include "hexcmap/io/input_error.h"
#include "text_format.h"
#include "text_scanner.h"

namespace hexcmap::io {
namespace {

using detail::iequals;
using detail::Text_scanner;

constexpr std::int64_t vtk_poly_line = 4;
constexpr std::int64_t vtk_voxel = 11;
constexpr std::int64_t vtk_hexahedron = 12;

// vtkCellType.h names; nullptr = not a VTK cell type.
const char* cell_type_name(std::int64_t t) {
  static constexpr const char* linear[] = {
      "empty cell", "vertex", "poly-vertex", "line", "poly-line", "triangle", "triangle strip",
      "polygon", "pixel", "quad", "tetra", "voxel", "hexahedron", "wedge", "pyramid",
      "pentagonal prism", "hexagonal prism"};
  static constexpr const char* quadratic[] = {  // 21..37
      "quadratic edge", "quadratic triangle", "quadratic quad", "quadratic tetra",
      "quadratic hexahedron", "quadratic wedge", "quadratic pyramid", "biquadratic quad",
      "triquadratic hexahedron", "quadratic-linear quad", "quadratic-linear wedge",
      "biquadratic-quadratic wedge", "biquadratic-quadratic hexahedron", "biquadratic triangle",
      "cubic line", "quadratic polygon", "triquadratic pyramid"};
  if (t >= 0 && t <= 16) return linear[t];
  if (t >= 21 && t <= 37) return quadratic[t - 21];
  if (t == 41) return "convex point set";
  if (t == 42) return "polyhedron";
  if (t >= 51 && t <= 56) return "parametric cell";
  if (t >= 60 && t <= 67) return "higher-order cell";
  if (t >= 68 && t <= 74) return "Lagrange cell";
  if (t >= 75 && t <= 81) return "Bezier cell";
  return nullptr;
}

// ---- number sources: one parser for ASCII and BINARY data -------------------

class Ascii_source {
 public:
  explicit Ascii_source(Text_scanner& sc) : sc_(sc) {}
  void begin(std::string_view section, std::uint64_t count) { sc_.begin_section(section, count); }
  void set_entry(std::uint64_t i) { sc_.set_entry(i); }
  std::int64_t next_int(const char* what) { return sc_.read_signed(what); }
  double next_real(const char* what) { return sc_.read_double(what); }
  /// Points at the value just read.
  [[noreturn]] void fail(const std::string& m) const {
    sc_.fail_at(sc_.offset() - 1, sc_.context() + m);
  }
  void done() {}
  /// Nothing to add about an ASCII value.
  std::string byte_order_hint(std::int64_t) const { return {}; }

 private:
  Text_scanner& sc_;
};

// Big-endian values right after the keyword line; the caller has checked
// that the bytes are there (require_binary), so reads never run past the end.
class Binary_source {
 public:
  Binary_source(Text_scanner& sc, std::string_view bytes, unsigned real_width)
      : sc_(sc),
        base_(reinterpret_cast<const unsigned char*>(bytes.data())),
        p_(base_ + sc.offset()),
        real_width_(real_width) {}
  void begin(std::string_view section, std::uint64_t count) { sc_.begin_section(section, count); }
  void set_entry(std::uint64_t i) { sc_.set_entry(i); }
  std::int64_t next_int(const char*) { return static_cast<std::int32_t>(be32()); }
  double next_real(const char*) {
    if (real_width_ == 4) return std::bit_cast<float>(be32());
    const std::uint64_t hi = be32();
    return std::bit_cast<double>(hi << 32 | be32());
  }
  [[noreturn]] void fail(const std::string& m) const {
    throw Input_error(sc_.name(), 0,
                      sc_.context() + m + " (binary data, byte offset " +
                          std::to_string((last_ ? last_ : p_) - base_) + ")");
  }
  /// Moves the scanner past the data read.
  void done() { sc_.seek(static_cast<std::size_t>(p_ - base_)); }
  /// For a count that makes no sense: what it reads as in the other byte
  /// order, when that is a plausible node count (little-endian writers are
  /// the common fault: legacy VTK BINARY is big-endian).
  std::string byte_order_hint(std::int64_t v) const {
    const std::uint32_t swapped = __builtin_bswap32(static_cast<std::uint32_t>(v));
    if (swapped > 64) return {};
    return "; read little-endian it is " + std::to_string(swapped) +
           ": the file is probably little-endian, but legacy VTK BINARY data is big-endian "
           "(write it as ASCII, or big-endian)";
  }

 private:
  std::uint32_t be32() {
    last_ = p_;
    const std::uint32_t v = std::uint32_t{p_[0]} << 24 | std::uint32_t{p_[1]} << 16 |
                            std::uint32_t{p_[2]} << 8 | std::uint32_t{p_[3]};
    p_ += 4;
    return v;
  }
  Text_scanner& sc_;
  const unsigned char* base_;
  const unsigned char* p_;
  const unsigned char* last_ = nullptr;
  unsigned real_width_;
};

// In BINARY files a keyword line ends with one newline, then the data.
void require_binary(Text_scanner& sc, std::string_view section, std::uint64_t entries,
                    std::uint64_t bytes_per_entry) {
  sc.skip_line();
  const std::uint64_t left = sc.remaining();
  if (entries <= left / bytes_per_entry) return;
  throw Input_error(sc.name(), 0,
                    std::string(section) + ": binary data ends after " +
                        std::to_string(left / bytes_per_entry) + " of " + std::to_string(entries) +
                        " entries (" + std::to_string(bytes_per_entry) + " bytes each, " +
                        std::to_string(left) + " bytes left)");
}

template <class Source>
void read_points(Source& src, std::uint64_t n, std::vector<Point3>& points) {
  src.begin("POINTS", n);
  points.resize(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    src.set_entry(i);
    for (double& c : points[i]) {
      c = src.next_real("a coordinate");
      if (!std::isfinite(c))
        src.fail("vertex " + std::to_string(i) + " has a non-finite coordinate " +
                 detail::number_text(c));
    }
  }
  src.done();
}

struct Cell_records {
  std::vector<Hex_vertices> hexes;         // the 8-node cells, in file order; after
                                           // read_types, only those taken as hexes
  std::vector<std::uint8_t> node_counts;   // per cell, clamped to 255
  std::vector<std::uint64_t> hex_cells;    // after read_types: the cell id of each hex
};

// Whether an 8-node cell of type t is a hexahedron: a hexahedron, a voxel
// (reordered), or a linear 3D cell whose type has a fixed node count other
// than 8 (tetra, wedge, pyramid, pentagonal or hexagonal prism), which only a
// writer that mislabels its hexes produces (the 2019 Symmetric Moving Frames
// meshes label them tetra).  Types that may hold 8 nodes (poly-vertex,
// poly-line, triangle strip, polygon, quadratic quad, polyhedron, Lagrange and
// Bezier cells) and 2D cells are not hexes.
bool taken_as_hex(std::int64_t t) {
  return t == vtk_hexahedron || t == vtk_voxel || t == 10 || (t >= 13 && t <= 16);
}

template <class Source>
std::uint32_t read_id(Source& src) {
  const std::int64_t id = src.next_int("a vertex id");
  if (id < 0) src.fail("vertex id " + std::to_string(id) + " is negative");
  if (id > std::numeric_limits<std::uint32_t>::max())
    src.fail("vertex id " + std::to_string(id) + " is out of range");
  return static_cast<std::uint32_t>(id);
}

template <class Source>
void read_cells(Source& src, std::uint64_t n, std::uint64_t size, Cell_records& out) {
  src.begin("CELLS", n);
  out.node_counts.resize(n);
  out.hexes.reserve(std::min(n, size / 9));
  std::uint64_t used = 0;  // values consumed, counts included
  for (std::uint64_t i = 0; i < n; ++i) {
    src.set_entry(i);
    if (used == size)
      src.fail("the first " + std::to_string(i) + " cells already use all " +
               std::to_string(size) + " values the CELLS header declares");
    const std::int64_t k = src.next_int("a node count");
    if (k < 0) src.fail("node count " + std::to_string(k) + " is negative" + src.byte_order_hint(k));
    if (static_cast<std::uint64_t>(k) > size - used - 1)
      src.fail("cell " + std::to_string(i) + " lists " + std::to_string(k) + " nodes but only " +
               std::to_string(size - used - 1) + " of the " + std::to_string(size) +
               " values the CELLS header declares are left" + src.byte_order_hint(k));
    used += 1 + static_cast<std::uint64_t>(k);
    out.node_counts[i] = static_cast<std::uint8_t>(std::min<std::int64_t>(k, 255));
    if (k == 8) {
      Hex_vertices& h = out.hexes.emplace_back();
      for (std::uint32_t& v : h) v = read_id(src);
    } else {
      for (std::int64_t j = 0; j < k; ++j) read_id(src);
    }
  }
  if (used != size) {
    src.begin("CELLS", 0);
    src.fail("the " + std::to_string(n) + " cell records hold " + std::to_string(used) +
             " values but the CELLS header declares " + std::to_string(size));
  }
  src.done();
}

std::string type_label(std::int64_t t) {
  return std::string(cell_type_name(t)) + " (type " + std::to_string(t) + ")";
}

template <class Source>
void read_types(Source& src, std::uint64_t n, Cell_records& cells, Read_report& report) {
  src.begin("CELL_TYPES", n);
  std::map<std::int64_t, std::size_t> relabelled, skipped;
  std::size_t h = 0, kept = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    src.set_entry(i);
    const std::int64_t t = src.next_int("a cell type");
    if (!cell_type_name(t))
      src.fail("cell " + std::to_string(i) + " has unknown cell type " + std::to_string(t));
    const unsigned k = cells.node_counts[i];
    if (k == 8) {
      Hex_vertices v = cells.hexes[h++];
      if (!taken_as_hex(t)) {
        ++skipped[t];
        continue;
      }
      if (t != vtk_hexahedron) {
        ++relabelled[t];
        if (t == vtk_voxel) {  // voxel order is x-fastest lexicographic
          std::swap(v[2], v[3]);
          std::swap(v[6], v[7]);
        }
      }
      cells.hexes[kept++] = v;
      cells.hex_cells.push_back(i);
    } else {
      if (t == vtk_hexahedron)
        src.fail("cell " + std::to_string(i) + " has type 12 (hexahedron) but " +
                 (k == 255 ? std::string("255 or more") : std::to_string(k)) +
                 " nodes instead of 8");
      ++skipped[t];
    }
  }
  src.done();
  cells.hexes.resize(kept);

  for (const auto& [t, count] : relabelled) {
    report.relabelled_hexes += count;
    if (t == vtk_voxel)
      report.warnings.push_back("converted " + std::to_string(count) +
                                " voxels (type 11) to hexahedra, reordering their vertices");
    else
      report.warnings.push_back("accepted " + std::to_string(count) + " 8-node cells labelled " +
                                type_label(t) + " as hexahedra");
  }
  if (!skipped.empty()) {
    std::string w;
    for (const auto& [t, count] : skipped) {
      report.skipped_cells += count;
      w += (w.empty() ? "" : ", ") + std::to_string(count) + " " + type_label(t);
    }
    report.warnings.push_back("skipped " + std::to_string(report.skipped_cells) +
                              " non-hex cells: " + w);
  }
}

// Bytes per value of a FIELD array in BINARY files; 0 = not skippable.
unsigned binary_width(std::string_view type) {
  for (auto [name, width] : std::initializer_list<std::pair<std::string_view, unsigned>>{
           {"unsigned_char", 1}, {"char", 1}, {"unsigned_short", 2}, {"short", 2},
           {"unsigned_int", 4}, {"int", 4}, {"vtkIdType", 4}, {"unsigned_long", 8}, {"long", 8},
           {"vtktypeint64", 8}, {"vtktypeuint64", 8}, {"float", 4}, {"double", 8}})
    if (iequals(type, name)) return width;
  return 0;
}

// "FIELD name n" and n arrays "name components tuples type" + data.
void skip_field(Text_scanner& sc, bool binary) {
  sc.begin_section("FIELD", 0);
  if (sc.token().empty()) sc.fail_eof("a field name");
  const std::uint64_t arrays = sc.read_unsigned("an array count");
  for (std::uint64_t a = 0; a < arrays; ++a) {
    sc.begin_section("FIELD", arrays);
    sc.set_entry(a);
    const std::string_view array = sc.token();
    if (array.empty()) sc.fail_eof("an array name");
    if (iequals(array, "NULL_ARRAY")) continue;
    const std::uint64_t components = sc.read_unsigned("a component count");
    const std::uint64_t tuples = sc.read_unsigned("a tuple count");
    const std::string_view type = sc.token();
    if (type.empty()) sc.fail_eof("a data type");
    std::uint64_t values;
    if (__builtin_mul_overflow(components, tuples, &values))
      sc.fail(sc.context() + "array size overflows");
    if (binary) {
      const unsigned width = binary_width(type);
      if (width == 0)
        sc.fail(sc.context() + "cannot skip a binary array of type " + Text_scanner::quote(type));
      require_binary(sc, "FIELD", values, width);
      sc.seek(sc.offset() + values * width);
    } else {
      sc.check_count_fits(values, 2);
      if (sc.skip_tokens(values) < values) sc.fail_eof("array values");
    }
  }
}

// Names of the POINT_DATA / CELL_DATA sections after where we stopped,
// found at line starts (cheap, and only for the report).
void list_tail_sections(std::string_view bytes, std::size_t from, Read_report& report) {
  std::size_t pos = from;
  while (pos < bytes.size()) {
    std::size_t nl = bytes.find('\n', pos);
    if (nl == std::string_view::npos) nl = bytes.size();
    std::string_view line = bytes.substr(pos, nl - pos);
    const std::size_t first = line.find_first_not_of(" \t");
    if (first != std::string_view::npos) {
      line.remove_prefix(first);
      const std::string_view word = line.substr(0, line.find_first_of(" \t\r"));
      for (std::string_view s : {"POINT_DATA", "CELL_DATA"})
        if (iequals(word, s)) report.skipped_sections.emplace_back(s);
    }
    pos = nl + 1;
  }
}

struct Header_line {
  std::string_view text;  // without the line break
  std::size_t next;       // offset of the following line
};
Header_line header_line(std::string_view bytes, std::size_t from) {
  std::size_t nl = bytes.find('\n', from);
  const std::size_t next = nl == std::string_view::npos ? bytes.size() : nl + 1;
  if (nl == std::string_view::npos) nl = bytes.size();
  std::string_view text = bytes.substr(from, nl - from);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  return {text, next};
}

// The first line, "# vtk DataFile Version X.Y"; returns it.
Header_line check_first_line(std::string_view bytes, const std::string& name) {
  const Header_line l1 = header_line(bytes, 0);
  {
    Text_scanner h(l1.text, name, false);
    const bool ok = iequals(h.token(), "#") && iequals(h.token(), "vtk") &&
                    iequals(h.token(), "DataFile") && iequals(h.token(), "Version");
    const std::string_view v = h.token();
    int major = 0, minor = 0;
    const char* end = v.data() + v.size();
    auto r = std::from_chars(v.data(), end, major);
    bool version_ok = r.ec == std::errc{} && r.ptr != end && *r.ptr == '.';
    if (version_ok) {
      r = std::from_chars(r.ptr + 1, end, minor);
      version_ok = r.ec == std::errc{} && r.ptr == end;
    }
    if (!ok || !version_ok)
      throw Input_error(name, 1,
                        "not a legacy VTK file: the first line should be "
                        "'# vtk DataFile Version X.Y', found " +
                            Text_scanner::quote(l1.text));
    if (major < 1 || major > 5)
      throw Input_error(name, 1, "unsupported VTK file version " + std::string(v));
  }
  return l1;
}

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r\v\f");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\v\f") - b + 1);
}

// The three header lines: the version, a title, ASCII or BINARY.  Returns
// whether the data is BINARY and, in `data_start`, the offset after them.
bool read_header(std::string_view bytes, const std::string& name, std::size_t& data_start) {
  const Header_line l1 = check_first_line(bytes, name);
  if (l1.next >= bytes.size()) throw Input_error(name, 1, "truncated header: no title line");
  const Header_line l2 = header_line(bytes, l1.next);
  if (l2.next >= bytes.size())
    throw Input_error(name, 2, "truncated header: no ASCII / BINARY line");
  const Header_line l3 = header_line(bytes, l2.next);
  const std::string_view format = trim(l3.text);
  data_start = l3.next;
  if (iequals(format, "ASCII")) return false;
  if (iequals(format, "BINARY")) return true;
  throw Input_error(name, 3, "expected ASCII or BINARY, found " + Text_scanner::quote(format));
}

// "DATASET UNSTRUCTURED_GRID", the only dataset type read.
void read_dataset_line(Text_scanner& sc, const std::string& name) {
  const std::string_view kw = sc.token();
  if (kw.empty()) throw Input_error(name, 0, "no DATASET line after the header");
  if (!iequals(kw, "DATASET"))
    sc.fail_at(sc.offset() - 1, "expected DATASET, found " + Text_scanner::quote(kw));
  const std::string_view type = sc.token();
  if (type.empty()) sc.fail_eof("a dataset type");
  if (!iequals(type, "UNSTRUCTURED_GRID"))
    sc.fail_at(sc.offset() - 1, "unsupported dataset type " + Text_scanner::quote(type) +
                                    " (only UNSTRUCTURED_GRID)");
}

// Reads the data of a section of `entries` entries of `per_entry` values
// each with read(source): BINARY, `width` bytes a value, after a check that
// the bytes are there; or ASCII, after a check that the text left can hold
// the values (2 bytes each at least).  Either way the values count against
// the token limit.
template <class Read>
void read_section_data(Text_scanner& sc, std::string_view bytes, bool binary, std::string_view section,
                       std::uint64_t entries, unsigned per_entry, unsigned width, Read&& read) {
  if (binary) {
    require_binary(sc, section, entries, std::uint64_t{per_entry} * width);
    sc.declare_tokens(entries, per_entry);
    Binary_source src(sc, bytes, width);
    read(src);
  } else {
    sc.check_count_fits(entries, 2 * std::size_t{per_entry});
    sc.declare_tokens(entries, per_entry);
    Ascii_source src(sc);
    read(src);
  }
}

// What the sections of a file hold, as far as they have been read.
struct Vtk_sections {
  Hex_mesh mesh;
  Cell_records cells;
  bool have_points = false, have_cells = false, have_types = false;
  std::uint64_t cell_count = 0;
  std::size_t cells_data_offset = 0;  // ASCII: where the CELLS records start
};

// "POINTS n float|double" and the points.
void read_points_section(Text_scanner& sc, std::string_view bytes, bool binary, std::vector<Point3>& points) {
  sc.begin_section("POINTS", 0);
  const std::uint64_t n = sc.read_unsigned("a point count");
  if (n > std::numeric_limits<std::uint32_t>::max())
    sc.fail(sc.context() + "point count " + std::to_string(n) + " exceeds 2^32 - 1");
  const std::string_view type = sc.token();
  if (type.empty()) sc.fail_eof("a data type");
  const unsigned width = iequals(type, "double") ? 8 : iequals(type, "float") ? 4 : 0;
  if (width == 0)
    sc.fail_at(sc.offset() - 1, "POINTS: unsupported data type " + Text_scanner::quote(type) +
                                    " (float or double)");
  read_section_data(sc, bytes, binary, "POINTS", n, 3, width, [&](auto& src) { read_points(src, n, points); });
}

// "CELLS n size" and the cell records (not the VTK 5 OFFSETS layout).
void read_cells_section(Text_scanner& sc, std::string_view bytes, bool binary, Vtk_sections& s) {
  sc.begin_section("CELLS", 0);
  s.cell_count = sc.read_unsigned("a cell count");
  const std::uint64_t size = sc.read_unsigned("a size");
  const std::size_t after_header = sc.offset();
  if (const std::string_view next = sc.token(); iequals(next, "OFFSETS"))
    sc.fail_at(sc.offset() - 1,
               "unsupported VTK 5 layout (OFFSETS / CONNECTIVITY arrays); "
               "save the file as legacy VTK 4.2 or earlier");
  sc.seek(after_header);
  if (s.cell_count > size)
    sc.fail(sc.context() + "cell count " + std::to_string(s.cell_count) + " exceeds the size " +
            std::to_string(size) + " (each cell record holds at least its node count)");
  read_section_data(sc, bytes, binary, "CELLS", size, 1, 4, [&](auto& src) {
    if (!binary) s.cells_data_offset = sc.offset();
    read_cells(src, s.cell_count, size, s.cells);
  });
}

// "CELL_TYPES n", n the count of CELLS, and the types.
void read_types_section(Text_scanner& sc, std::string_view bytes, bool binary, Vtk_sections& s,
                        Read_report& report) {
  sc.begin_section("CELL_TYPES", 0);
  const std::uint64_t n = sc.read_unsigned("a cell count");
  if (n != s.cell_count)
    sc.fail(sc.context() + "count " + std::to_string(n) + " differs from the " +
            std::to_string(s.cell_count) + " cells of CELLS");
  read_section_data(sc, bytes, binary, "CELL_TYPES", n, 1, 4, [&](auto& src) { read_types(src, n, s.cells, report); });
}

// Keyword `kw` at `kw_offset` after POINTS, CELLS and CELL_TYPES: the
// attribute sections are named in the report, anything else but a number
// is ignored with a warning.
void note_tail(Text_scanner& sc, std::string_view bytes, std::string_view kw, std::size_t kw_offset,
               Read_report& report) {
  if (iequals(kw, "POINT_DATA") || iequals(kw, "CELL_DATA") || iequals(kw, "FIELD") ||
      iequals(kw, "METADATA")) {
    list_tail_sections(bytes, kw_offset, report);
    if (report.skipped_sections.empty()) report.skipped_sections.emplace_back(kw);
  } else if (detail::looks_numeric(kw)) {
    sc.fail_keyword(kw, kw_offset);
  } else {
    report.warnings.push_back("ignored the rest of the file from line " +
                              std::to_string(sc.line_at(kw_offset)) + " (" +
                              Text_scanner::quote(kw) + ")");
  }
}

// The sections after the DATASET line, until everything a Hex_mesh needs
// is read (attributes are not) or the file ends.
Vtk_sections read_sections(Text_scanner& sc, std::string_view bytes, bool binary, Read_report& report) {
  Vtk_sections s;
  for (;;) {
    sc.end_section();
    const std::string_view kw = sc.token();
    if (kw.empty()) break;
    const std::size_t kw_offset = sc.offset() - kw.size();
    auto once = [&](bool& seen) {
      if (seen) sc.fail_at(kw_offset, "second " + std::string(kw) + " section");
      seen = true;
    };
    if (s.have_points && s.have_cells && s.have_types) {
      note_tail(sc, bytes, kw, kw_offset, report);
      break;
    }
    if (iequals(kw, "POINTS")) {
      once(s.have_points);
      read_points_section(sc, bytes, binary, s.mesh.points);
    } else if (iequals(kw, "CELLS")) {
      once(s.have_cells);
      read_cells_section(sc, bytes, binary, s);
    } else if (iequals(kw, "CELL_TYPES")) {
      once(s.have_types);
      if (!s.have_cells) sc.fail_at(kw_offset, "CELL_TYPES before CELLS is not supported");
      read_types_section(sc, bytes, binary, s, report);
    } else if (iequals(kw, "FIELD")) {
      skip_field(sc, binary);
      report.skipped_sections.emplace_back("FIELD");
    } else if (iequals(kw, "POINT_DATA") || iequals(kw, "CELL_DATA")) {
      sc.fail_at(kw_offset, std::string(kw) + " before " +
                                (s.have_points ? s.have_cells ? "CELL_TYPES" : "CELLS" : "POINTS"));
    } else {
      sc.fail_keyword(kw, kw_offset);
    }
  }
  return s;
}

}  // namespace

void check_vtk_start(std::string_view start, const std::string& name) {
  if (start.find('\n') == std::string_view::npos && start.size() < 256) return;  // undecided
  check_first_line(start, name);
}

Hex_mesh parse_vtk(std::string_view bytes, const std::string& name, Read_report* report_out,
                   const Read_limits& limits) {
  Read_report local;
  Read_report& report = report_out ? *report_out : local;
  report = Read_report{};
  if (bytes.empty()) throw Input_error(name, 0, "empty file");
  std::size_t data_start = 0;
  const bool binary = read_header(bytes, name, data_start);
  report.format = binary ? "vtk-binary" : "vtk-ascii";

  Text_scanner sc(bytes, name, false);
  sc.set_token_limit(limits.max_tokens);
  sc.seek(data_start);
  read_dataset_line(sc, name);
  Vtk_sections s = read_sections(sc, bytes, binary, report);

  if (!s.have_points) throw Input_error(name, 0, "no POINTS section");
  if (!s.have_cells) throw Input_error(name, 0, "no CELLS section");
  if (!s.have_types) throw Input_error(name, 0, "no CELL_TYPES section");
  if (s.cells.hexes.empty())
    throw Input_error(name, 0,
                      "no hexahedra: none of the " + std::to_string(s.cell_count) +
                          " cells has 8 nodes and a volume type");
  Hex_mesh mesh = std::move(s.mesh);
  mesh.hexes = std::move(s.cells.hexes);

  const auto locate = [&](std::size_t h) {
    const std::uint64_t cell = s.cells.hex_cells[h];
    std::size_t line = 0;
    if (!binary) {  // the records were valid, so this rescan cannot fail
      Text_scanner rescan(bytes, name, false);
      rescan.seek(s.cells_data_offset);
      for (std::uint64_t c = 0; c < cell; ++c) rescan.skip_tokens(rescan.read_unsigned(""));
      rescan.skip_space();
      line = rescan.line_at(rescan.offset());
    }
    return detail::Hex_location{cell, line};
  };
  detail::finish_mesh(mesh, name, 0, locate, report);
  return mesh;
}

void write_vtk(const std::string& path, const Hex_mesh& mesh,
               const std::vector<Cell_array>& cell_data, const std::vector<Polyline>& lines) {
  detail::check_writable(path, mesh, lines);
  for (const Cell_array& a : cell_data) {
    const auto bad = [&](const std::string& what) {
      throw std::invalid_argument("cannot write '" + path + "': cell array '" + a.name + "' " +
                                  what);
    };
    if (a.name.empty()) bad("has an empty name");
    if (std::any_of(a.name.begin(), a.name.end(),
                    [](char c) { return static_cast<unsigned char>(c) <= ' '; }))
      bad("has whitespace in its name");
    if (a.hex_values.size() != mesh.hexes.size())
      bad("has " + std::to_string(a.hex_values.size()) + " hex values for " +
          std::to_string(mesh.hexes.size()) + " hexes");
    if (!a.line_values.empty() && a.line_values.size() != lines.size())
      bad("has " + std::to_string(a.line_values.size()) + " line values for " +
          std::to_string(lines.size()) + " lines");
  }

  Atomic_file file(path);
  detail::Number_writer out(file);
  out.counted("# vtk DataFile Version 3.0\nhexcmap\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ", mesh.points.size(),
              " double\n");
  out.points(mesh.points, "\n");

  const std::size_t cell_count = mesh.hexes.size() + lines.size();
  std::size_t size = 9 * mesh.hexes.size();
  for (const Polyline& l : lines) size += 1 + l.vertices.size();
  out.text("CELLS ");
  out.integer(cell_count);
  out.text(" ");
  out.integer(size);
  out.text("\n");
  for (const Hex_vertices& h : mesh.hexes) {
    out.text("8");
    for (std::uint32_t v : h) {
      out.text(" ");
      out.integer(v);
    }
    out.text("\n");
  }
  for (const Polyline& l : lines) {
    out.integer(l.vertices.size());
    for (std::uint32_t v : l.vertices) {
      out.text(" ");
      out.integer(v);
    }
    out.text("\n");
  }
  out.counted("CELL_TYPES ", cell_count, "\n");
  for (std::size_t i = 0; i < mesh.hexes.size(); ++i) out.text("12\n");
  for (std::size_t i = 0; i < lines.size(); ++i) out.text("4\n");
  static_assert(vtk_hexahedron == 12 && vtk_poly_line == 4);

  if (!cell_data.empty()) {
    out.counted("CELL_DATA ", cell_count, "\n");
    for (const Cell_array& a : cell_data) {
      out.text("SCALARS ");
      out.text(a.name);
      out.text(" double 1\nLOOKUP_TABLE default\n");
      for (double v : a.hex_values) {
        out.real(v);
        out.text("\n");
      }
      for (std::size_t i = 0; i < lines.size(); ++i) {
        out.real(a.line_values.empty() ? 0.0 : a.line_values[i]);
        out.text("\n");
      }
    }
  }
  out.flush();
  file.commit();
}

}  // namespace hexcmap::io
