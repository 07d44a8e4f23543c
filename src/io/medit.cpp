// MEDIT ASCII (.mesh) reader and writer.
#include "hexcmap/io/medit.h"

#include <cmath>
#include <cstdint>
#include <limits>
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

// Blocks we skip: name and numbers per entry in 3D (libMeshb's field lists:
// ids plus a reference for elements, one id for the Required* / Corners /
// Ridges lists, 3 reals for Normals / Tangents).
struct Skipped_keyword {
  std::string_view name;
  unsigned tokens_per_entry;
};
constexpr Skipped_keyword skipped_keywords[] = {
    {"Edges", 3},
    {"Triangles", 4},
    {"Quadrilaterals", 5},
    {"Quads", 5},  // non-standard alias written by some published meshes
    {"Tetrahedra", 5},
    {"Prisms", 7},
    {"Pentahedra", 7},
    {"Pyramids", 6},
    {"Corners", 1},
    {"Ridges", 1},
    {"RequiredVertices", 1},
    {"RequiredEdges", 1},
    {"RequiredTriangles", 1},
    {"RequiredQuadrilaterals", 1},
    {"Normals", 3},
    {"Tangents", 3},
    {"NormalAtVertices", 2},
    {"NormalAtTriangleVertices", 3},
    {"NormalAtQuadrilateralVertices", 4},
    {"TangentAtEdgeVertices", 3},
    {"EdgesP2", 4},
    {"TrianglesP2", 7},
    {"QuadrilateralsQ2", 10},
    {"TetrahedraP2", 11},
    {"HexahedraQ2", 28},
};

const Skipped_keyword* find_skipped(std::string_view kw) {
  for (const Skipped_keyword& k : skipped_keywords)
    if (iequals(kw, k.name)) return &k;
  return nullptr;
}

// Each entry is at least one character per token plus a separator.
constexpr std::size_t min_bytes(unsigned tokens) { return 2 * std::size_t{tokens}; }

double read_coordinate(Text_scanner& sc, std::uint64_t vertex) {
  const double x = sc.read_double("a coordinate");
  if (!std::isfinite(x))
    sc.fail_at(sc.offset() - 1, sc.context() + "vertex " + std::to_string(vertex + 1) +
                                    " has a non-finite coordinate " +
                                    Text_scanner::quote(sc.last_token()));
  return x;
}

void read_vertices(Text_scanner& sc, Hex_mesh& mesh) {
  const std::uint64_t n = sc.read_unsigned("a vertex count");
  if (n > std::numeric_limits<std::uint32_t>::max())
    sc.fail(sc.context() + "vertex count " + std::to_string(n) + " exceeds 2^32 - 1");
  sc.check_count_fits(n, min_bytes(4));
  sc.declare_tokens(n, 4);
  sc.begin_section("Vertices", n);
  mesh.points.resize(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    sc.set_entry(i);
    Point3& p = mesh.points[i];
    p[0] = read_coordinate(sc, i);
    p[1] = read_coordinate(sc, i);
    p[2] = read_coordinate(sc, i);
    sc.read_signed("a reference");
  }
}

// Returns the offset where the entries start (for locating a hex later).
std::size_t read_hexahedra(Text_scanner& sc, Hex_mesh& mesh) {
  const std::uint64_t n = sc.read_unsigned("a hexahedron count");
  sc.check_count_fits(n, min_bytes(9));
  sc.declare_tokens(n, 9);
  const std::size_t data_offset = sc.offset();
  sc.begin_section("Hexahedra", n);
  mesh.hexes.resize(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    sc.set_entry(i);
    for (std::uint32_t& v : mesh.hexes[i]) {
      const std::uint64_t id = sc.read_unsigned("a vertex id");
      if (id - 1 >= std::numeric_limits<std::uint32_t>::max()) {  // 0 wraps around
        sc.fail_at(sc.offset() - 1,
                   sc.context() + "hex " + std::to_string(i + 1) + ": vertex id " +
                       std::to_string(id) +
                       (id == 0 ? " (MEDIT vertex ids are one-based)" : " is out of range"));
      }
      v = static_cast<std::uint32_t>(id - 1);
    }
    sc.read_signed("a reference");
  }
  return data_offset;
}

}  // namespace

void check_medit_start(std::string_view start, const std::string& name) {
  // Text starts with a keyword (or a comment): binary data shows in its first
  // token.  A stray byte further on is left to the parser, which names its line.
  const std::size_t first = start.find_first_not_of(" \t\n\v\f\r");
  if (first == std::string_view::npos) return;
  std::size_t bad = std::string_view::npos;
  for (std::size_t i = first; i < start.size() && i < first + 64; ++i) {
    const auto c = static_cast<unsigned char>(start[i]);
    if (c == ' ' || (c >= '\t' && c <= '\r')) break;
    if (c < 0x20 || c >= 0x7f) {
      bad = i;
      break;
    }
  }
  if (bad == std::string_view::npos) return;
  // libMeshb's binary files start with the 32-bit code 1 in the writer's byte order.
  const bool meshb = start.size() >= 4 && (start.substr(0, 4) == std::string_view("\1\0\0\0", 4) ||
                                           start.substr(0, 4) == std::string_view("\0\0\0\1", 4));
  throw Input_error(name, 0,
                    "binary data (byte " + std::to_string(static_cast<unsigned char>(start[bad])) + " at offset " +
                        std::to_string(bad) + ")" +
                        (meshb ? ": this is a binary MEDIT file (.meshb, libMeshb's code 1 at its start)"
                               : ": not an ASCII MEDIT file") +
                        "; hexcmap reads ASCII .mesh files (libMeshb's or gmsh's converters write them)");
}

Hex_mesh parse_medit(std::string_view text, const std::string& name, Read_report* report_out,
                     const Read_limits& limits) {
  Read_report local;
  Read_report& report = report_out ? *report_out : local;
  report = Read_report{};
  report.format = "medit";
  if (text.empty()) throw Input_error(name, 0, "empty file");
  check_medit_start(text, name);

  Text_scanner sc(text, name, /*hash_comments=*/true);
  sc.set_token_limit(limits.max_tokens);
  if (!sc.skip_space()) throw Input_error(name, 0, "empty file (only whitespace and comments)");

  Hex_mesh mesh;
  bool have_version = false, have_dimension = false, have_vertices = false, have_hexes = false;
  std::size_t hex_data_offset = 0;  // where the Hexahedra entries start, for the locator

  for (;;) {
    sc.end_section();
    const std::string_view kw = sc.token();
    if (kw.empty() || iequals(kw, "End")) break;
    const std::size_t kw_offset = sc.offset() - kw.size();
    auto once = [&](bool& seen) {
      if (seen) sc.fail_at(kw_offset, "second " + std::string(kw) + " section");
      seen = true;
    };

    if (iequals(kw, "MeshVersionFormatted")) {
      once(have_version);
      sc.begin_section("MeshVersionFormatted", 0);
      const std::uint64_t v = sc.read_unsigned("a version number");
      if (v < 1 || v > 4)
        report.warnings.push_back("unknown MeshVersionFormatted " + std::to_string(v) +
                                  " (known: 1 to 4); read as ASCII text anyway");
    } else if (iequals(kw, "MeshVersionUnformatted")) {
      sc.fail_at(kw_offset, "binary MEDIT (MeshVersionUnformatted) is not supported");
    } else if (iequals(kw, "Dimension")) {
      once(have_dimension);
      sc.begin_section("Dimension", 0);
      const std::uint64_t d = sc.read_unsigned("a dimension");
      if (d != 3)
        sc.fail_at(sc.offset() - 1, "Dimension " + std::to_string(d) +
                                        " is not supported (hex meshes need Dimension 3)");
    } else if (iequals(kw, "Vertices")) {
      once(have_vertices);
      if (!have_dimension)
        report.warnings.push_back("no Dimension before Vertices; assumed Dimension 3");
      have_dimension = true;
      sc.begin_section("Vertices", 0);
      read_vertices(sc, mesh);
    } else if (iequals(kw, "Hexahedra")) {
      once(have_hexes);
      sc.begin_section("Hexahedra", 0);
      hex_data_offset = read_hexahedra(sc, mesh);
    } else if (const Skipped_keyword* skip = find_skipped(kw)) {
      sc.begin_section(skip->name, 0);
      const std::uint64_t n = sc.read_unsigned("an entry count");
      sc.check_count_fits(n, min_bytes(skip->tokens_per_entry));
      sc.declare_tokens(n, skip->tokens_per_entry);
      sc.begin_section(skip->name, n);
      const std::uint64_t tokens = n * skip->tokens_per_entry;  // no overflow: n fits the text
      const std::uint64_t got = sc.skip_tokens(tokens);
      if (got < tokens) {
        sc.set_entry(got / skip->tokens_per_entry);
        sc.fail_eof("an entry");
      }
      report.skipped_sections.emplace_back(skip->name);
    } else {
      sc.fail_keyword(kw, kw_offset);
    }
  }

  if (!have_vertices) throw Input_error(name, 0, "no Vertices section");
  if (mesh.hexes.empty())
    throw Input_error(name, 0,
                      have_hexes ? "no hexahedra (the Hexahedra section is empty)"
                                 : "no hexahedra (no Hexahedra section)");

  // Element checks need the hex's line only on failure: rescan then.
  const auto locate = [&](std::size_t h) {
    Text_scanner rescan(text, name, true);
    rescan.seek(hex_data_offset);
    rescan.skip_tokens(std::uint64_t{h} * 9);
    rescan.skip_space();
    return detail::Hex_location{h + 1, rescan.line_at(rescan.offset())};
  };
  detail::finish_mesh(mesh, name, 1, locate, report);
  return mesh;
}

void write_medit(const std::string& path, const Hex_mesh& mesh, const Medit_extras& extras) {
  detail::check_writable(path, mesh, extras.lines);
  if ((!extras.hex_refs.empty() && extras.hex_refs.size() != mesh.hexes.size()) ||
      (!extras.line_refs.empty() && extras.line_refs.size() != extras.lines.size()))
    throw std::invalid_argument("cannot write '" + path + "': a reference array of the wrong size");
  Atomic_file file(path);
  detail::Number_writer out(file);
  out.counted("MeshVersionFormatted 2\nDimension 3\nVertices\n", mesh.points.size(), "\n");
  out.points(mesh.points, " 0\n");
  out.counted("Hexahedra\n", mesh.hexes.size(), "\n");
  const auto reference = [&out](const std::vector<std::int64_t>& refs, std::size_t i) {
    const std::int64_t r = refs.empty() ? 0 : refs[i];
    if (r < 0) out.text("-");
    out.integer(static_cast<std::uint64_t>(r < 0 ? -r : r));
    out.text("\n");
  };
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    for (std::uint32_t v : mesh.hexes[h]) {
      out.integer(std::uint64_t{v} + 1);
      out.text(" ");
    }
    reference(extras.hex_refs, h);
  }
  std::size_t edges = 0;
  for (const Polyline& l : extras.lines) edges += l.vertices.size() - 1;
  if (edges > 0) {
    out.counted("Edges\n", edges, "\n");
    for (std::size_t l = 0; l < extras.lines.size(); ++l)
      for (std::size_t i = 1; i < extras.lines[l].vertices.size(); ++i) {
        out.integer(std::uint64_t{extras.lines[l].vertices[i - 1]} + 1);
        out.text(" ");
        out.integer(std::uint64_t{extras.lines[l].vertices[i]} + 1);
        out.text(" ");
        reference(extras.line_refs, l);
      }
  }
  out.text("End\n");
  out.flush();
  file.commit();
}

}  // namespace hexcmap::io
