#include "hexcmap/view/page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/io/atomic_file.h"
#include "hexcmap/io/output_path.h"
#include "resources.h"

namespace hexcmap::view {

namespace {

using Json = nlohmann::ordered_json;

// ---- binary buffers ------------------------------------------------------

/// Little-endian bytes of an array of unsigned integers of `width` bytes.
template <class T>
std::string le_bytes(const std::vector<T>& v, int width) {
  std::string s;
  s.reserve(v.size() * width);
  for (const T x : v) {
    const auto u = static_cast<std::uint64_t>(x);
    for (int b = 0; b < width; ++b) s.push_back(static_cast<char>(u >> (8 * b) & 0xff));
  }
  return s;
}

std::string base64(std::string_view bytes) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t n = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                            static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out.push_back(digits[n >> (6 * k) & 63]);
  }
  if (i < bytes.size()) {
    std::uint32_t n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out.push_back(digits[n >> 18 & 63]);
    out.push_back(digits[n >> 12 & 63]);
    out.push_back(i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=');
    out.push_back('=');
  }
  return out;
}

/// A buffer for the page: {"type": "u8" | "u16" | "u32", "data": base64}.
/// The narrowest unsigned type that holds every value (u8 when `allow_u8`).
template <class T>
Json buffer(const std::vector<T>& v, bool allow_u8 = false) {
  std::uint64_t top = 0;
  for (const T x : v) top = std::max<std::uint64_t>(top, static_cast<std::uint64_t>(x));
  const int width = allow_u8 && top <= 0xff ? 1 : top <= 0xffff ? 2 : 4;
  if (top > 0xffffffffu) throw std::logic_error("view: a buffer value beyond 32 bits");
  return {{"type", width == 1 ? "u8" : width == 2 ? "u16" : "u32"}, {"data", base64(le_bytes(v, width))}};
}

// ---- colours -------------------------------------------------------------

using Rgb = std::array<double, 3>;

Rgb hsv(double h, double s, double v) {
  h = (h - std::floor(h)) * 6;
  const int i = static_cast<int>(h) % 6;
  const double f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (i) {
    case 0: return {v, t, p};
    case 1: return {q, v, p};
    case 2: return {p, v, t};
    case 3: return {p, q, v};
    case 4: return {t, p, v};
    default: return {v, p, q};
  }
}

std::string hex_colour(const Rgb& c) {
  char b[8];
  const auto byte = [](double x) { return static_cast<int>(std::lround(std::clamp(x, 0.0, 1.0) * 255)); };
  std::snprintf(b, sizeof b, "#%02x%02x%02x", byte(c[0]), byte(c[1]), byte(c[2]));
  return b;
}

/// Colour distance where brightness does not count (the page shades the
/// surface, which scales a colour): the colours scaled to a max channel of 1,
/// green weighted most, as the eye does.
double chroma_distance(const Rgb& a, const Rgb& b) {
  const double ma = std::max({a[0], a[1], a[2], 1e-9}), mb = std::max({b[0], b[1], b[2], 1e-9});
  const double w[3] = {0.30, 0.59, 0.11};
  double d = 0;
  for (int k = 0; k < 3; ++k) d += w[k] * (a[k] / ma - b[k] / mb) * (a[k] / ma - b[k] / mb);
  return std::sqrt(d);
}

/// One colour per component, all different in hue / saturation (so that
/// shading cannot make two alike), none as saturated as the singular
/// curves' colours (saturation 0.3 to 0.8); each component gets, of the colours left, the one
/// farthest from its already coloured neighbours (components across a
/// face), so neighbours stay apart.
std::vector<std::string> component_palette(std::size_t n, const std::vector<std::vector<std::uint32_t>>& neighbours) {
  // Candidates spread evenly over the hue / saturation annulus (Vogel's
  // sunflower spiral: the golden angle in hue, the square root of the index
  // in saturation), all of one value.
  std::vector<Rgb> candidates(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = std::sqrt((static_cast<double>(i) + 0.5) / static_cast<double>(n));
    candidates[i] = hsv(0.04 + 0.3819660112501051 * static_cast<double>(i), 0.3 + 0.5 * r, 0.95);
  }
  std::vector<int> chosen(n, -1);
  std::vector<bool> used(n, false);
  // Order: by decreasing degree (the most constrained first).
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return neighbours[a].size() > neighbours[b].size(); });
  const bool exhaustive = n <= 4000;  // O(n^2 degree) beyond: take candidates in turn
  std::size_t next = 0;
  for (const std::uint32_t c : order) {
    int best = -1;
    if (exhaustive) {
      double best_d = -1;
      for (std::size_t k = 0; k < n; ++k) {
        if (used[k]) continue;
        double d = 10;
        for (const std::uint32_t m : neighbours[c])
          if (chosen[m] >= 0) d = std::min(d, chroma_distance(candidates[k], candidates[chosen[m]]));
        if (d > best_d + 1e-12) best_d = d, best = static_cast<int>(k);
      }
    } else {
      while (used[next]) ++next;
      best = static_cast<int>(next);
    }
    used[best] = true;
    chosen[c] = best;
  }
  std::vector<std::string> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = hex_colour(candidates[chosen[i]]);
  return out;
}

/// Singular curves: saturated colours, warm for interior curves (valence 3
/// red, 5 blue, others magenta), others for boundary ones (1 amber, 3 teal,
/// others green).
std::string curve_colour(int valence, bool boundary) {
  if (!boundary) return valence == 3 ? "#ff0000" : valence == 5 ? "#0000ff" : "#ff00ff";
  return valence == 1 ? "#ffa000" : valence == 3 ? "#00a0a0" : "#00b000";
}

// ---- faces ---------------------------------------------------------------

struct Faces {
  std::vector<std::uint32_t> hex;    ///< the hex the face is listed from
  std::vector<std::uint8_t> local;   ///< its face 0..5 (hex_faces_outward)
  std::vector<std::uint32_t> other;  ///< the hex across + 1, 0 on the boundary
  std::size_t boundary = 0;
};

struct Quad_key {
  std::array<std::uint32_t, 4> v;
  bool operator==(const Quad_key&) const = default;
};
struct Quad_hash {
  std::size_t operator()(const Quad_key& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const auto x : k.v) h = (h ^ x) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

/// Every face once, in order of first sight (hex by hex, face by face).
Faces faces_of(const Hex_mesh& mesh) {
  Faces f;
  std::unordered_map<Quad_key, std::uint32_t, Quad_hash> seen;
  seen.reserve(mesh.hexes.size() * 4);
  for (std::uint32_t h = 0; h < mesh.hexes.size(); ++h)
    for (std::uint8_t l = 0; l < 6; ++l) {
      Quad_key k;
      for (int i = 0; i < 4; ++i) k.v[i] = mesh.hexes[h][hex_faces_outward[l][i]];
      std::sort(k.v.begin(), k.v.end());
      const auto [it, fresh] = seen.try_emplace(k, static_cast<std::uint32_t>(f.hex.size()));
      if (fresh) {
        f.hex.push_back(h);
        f.local.push_back(l);
        f.other.push_back(0);
      } else {
        f.other[it->second] = h + 1;
        seen.erase(it);  // a manifold mesh has no third
      }
    }
  f.boundary = static_cast<std::size_t>(std::count(f.other.begin(), f.other.end(), 0u));
  return f;
}

// ---- numbers in the page -------------------------------------------------

std::string full(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string html_escape(std::string_view s) {
  std::string o;
  for (const char c : s) switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  return o;
}

/// Script text inlined in a <script> element: "</script" would end it
/// early and "<!--" open an escaped state; the embedded scripts hold
/// neither (checked here, before a page is written).
std::string_view inline_script(std::string_view name) {
  const std::string_view s = detail::resource(name);
  std::string lower(s);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos)
    throw std::logic_error("view: " + std::string(name) + " holds </script or <!-- and cannot be inlined");
  return s;
}

/// JSON for a <script> element: '<' only occurs in JSON strings, where
/// \u003c reads the same.
std::string inline_json(const Json& j) {
  std::string o;
  for (const char c : j.dump()) {
    if (c == '<') o += "\\u003c";
    else o += c;
  }
  return o;
}

/// The template with each marker <!--hexcmap:NAME--> or /*hexcmap:NAME*/
/// replaced by parts[NAME]; markers are looked for in the template only.
std::string assemble(std::string_view tpl, const std::map<std::string, std::string_view>& parts) {
  std::string out;
  std::size_t at = 0;
  std::set<std::string_view> used;
  while (true) {
    const std::size_t a = tpl.find("<!--hexcmap:", at), b = tpl.find("/*hexcmap:", at);
    const std::size_t m = std::min(a, b);
    if (m == std::string_view::npos) break;
    const bool html = m == a;
    const std::size_t name_at = m + (html ? 12 : 10);
    const std::size_t end = tpl.find(html ? "-->" : "*/", name_at);
    if (end == std::string_view::npos) throw std::logic_error("view: an unclosed marker in the page template");
    const auto it = parts.find(std::string(tpl.substr(name_at, end - name_at)));
    if (it == parts.end()) throw std::logic_error("view: the page template has an unknown marker");
    out += tpl.substr(at, m - at);
    out += it->second;
    used.insert(it->first);
    at = end + (html ? 3 : 2);
  }
  out += tpl.substr(at);
  if (used.size() != parts.size()) throw std::logic_error("view: the page template misses a marker");
  return out;
}

/// A table cell holding a number: shown rounded, data-value exact.
std::string cell(const std::string& key, double value, const std::string& shown) {
  return "<td data-key=\"" + key + "\" data-value=\"" + full(value) + "\">" + shown + "</td>";
}

std::string table1_html(const Table1_row& r) {
  std::string h = "<table id=\"table1\" class=\"numbers\">\n<caption>Table 1 row (as <code>hexcmap align --json</code>)</caption>\n";
  h += "<tr><th></th><th>hexes</th><th>components</th><th>SJ min</th><th>SJ mean</th></tr>\n";
  h += "<tr><th>input</th>" + cell("hexes_before", static_cast<double>(r.hexes_before), std::to_string(r.hexes_before)) +
       cell("components_before", static_cast<double>(r.components_before), std::to_string(r.components_before)) +
       cell("sj_before.min", r.sj_before.min, fixed(r.sj_before.min, 3)) +
       cell("sj_before.mean", r.sj_before.mean, fixed(r.sj_before.mean, 3)) + "</tr>\n";
  h += "<tr><th>aligned</th>" + cell("hexes_after", static_cast<double>(r.hexes_after), std::to_string(r.hexes_after)) +
       cell("components_after", static_cast<double>(r.components_after), std::to_string(r.components_after)) +
       cell("sj_after.min", r.sj_after.min, fixed(r.sj_after.min, 3)) +
       cell("sj_after.mean", r.sj_after.mean, fixed(r.sj_after.mean, 3)) + "</tr>\n";
  h += "<tr><th>AR</th>" + cell("ar", r.ar, fixed(100 * r.ar, 1) + "%") + "<th>Hausdorff</th>" +
       cell("hausdorff_ratio", r.hausdorff_ratio, r.hausdorff_ratio < 5e-7 ? std::string("0") : fixed(r.hausdorff_ratio, 6)) +
       "<td></td></tr>\n</table>\n";
  return h;
}

std::string summary_html(const std::vector<const Page_mesh*>& meshes) {
  std::string h = "<table id=\"summary\" class=\"numbers\">\n<tr><th></th><th>hexes</th><th>components</th><th>blocks</th>"
                  "<th>singular curves</th><th>B-edges</th></tr>\n";
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const Page_mesh& m = *meshes[i];
    std::string p = std::to_string(i);  // "m0.", ... (GCC 12 warns falsely on "m" + string)
    p.insert(p.begin(), 'm');
    p += '.';
    h += "<tr><th>" + html_escape(m.name) + "</th>" +
         cell(p + "hexes", static_cast<double>(m.info.hexes), std::to_string(m.info.hexes)) +
         cell(p + "components", static_cast<double>(m.base.components), std::to_string(m.base.components)) +
         cell(p + "blocks", static_cast<double>(m.base.blocks), std::to_string(m.base.blocks)) +
         cell(p + "singular_curves", static_cast<double>(m.info.curves.size()), std::to_string(m.info.curves.size())) +
         cell(p + "b_edges", static_cast<double>(m.base.b_edges.size()), std::to_string(m.base.b_edges.size())) +
         "</tr>\n";
  }
  return h + "</table>\n";
}

struct Frame {
  Point3 origin{}, extent{};
};

Frame shared_frame(const std::vector<const Page_mesh*>& meshes) {
  Point3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto* m : meshes)
    for (const auto& p : m->mesh.points)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  Frame f;
  f.origin = lo;
  for (int k = 0; k < 3; ++k) f.extent[k] = hi[k] > lo[k] ? hi[k] - lo[k] : 1.0;
  return f;
}

/// The data the script reads for one mesh, and the mesh's summary.
Json mesh_json(const Page_mesh& m, const Frame& frame, Page_report::Mesh_summary& summary) {
  const Hex_mesh& mesh = m.mesh;
  std::vector<std::uint32_t> q;
  q.reserve(mesh.points.size() * 3);
  for (const auto& p : mesh.points)
    for (int k = 0; k < 3; ++k)
      q.push_back(static_cast<std::uint32_t>(std::lround(std::clamp((p[k] - frame.origin[k]) / frame.extent[k], 0.0, 1.0) * 65535)));
  std::vector<std::uint32_t> hexes;
  hexes.reserve(mesh.hexes.size() * 8);
  for (const auto& h : mesh.hexes) hexes.insert(hexes.end(), h.begin(), h.end());

  const Faces faces = faces_of(mesh);
  const std::size_t nc = m.base.components;
  std::vector<std::vector<std::uint32_t>> neighbours(nc);
  std::vector<bool> visible(nc, false);
  for (std::size_t f = 0; f < faces.hex.size(); ++f) {
    const std::uint32_t a = m.base.hex_component[faces.hex[f]];
    if (faces.other[f] == 0) {
      visible[a] = true;
      continue;
    }
    const std::uint32_t b = m.base.hex_component[faces.other[f] - 1];
    if (a != b) neighbours[a].push_back(b), neighbours[b].push_back(a);
  }
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }

  std::vector<std::uint32_t> sj;  // [-1, 1] to 0..65535
  sj.reserve(m.info.scaled_jacobian.size());
  for (const double s : m.info.scaled_jacobian)
    sj.push_back(static_cast<std::uint32_t>(std::lround((std::clamp(s, -1.0, 1.0) + 1) / 2 * 65535)));

  std::vector<std::uint32_t> block_sizes, block_component(m.base.block_lattices.size(), 0);
  for (const auto& b : m.base.block_lattices)
    for (const int s : b.size) block_sizes.push_back(static_cast<std::uint32_t>(s));
  for (std::size_t h = 0; h < m.base.hex_block.size(); ++h)
    block_component[m.base.hex_block[h]] = m.base.hex_component[h];

  Json curves = Json::array();
  std::vector<std::uint32_t> curve_vertices, curve_offsets{0};
  for (const auto& c : m.info.curves) {
    curves.push_back({{"type", c.type}, {"valence", c.valence}, {"boundary", c.boundary}, {"closed", c.closed},
                      {"colour", curve_colour(c.valence, c.boundary)}});
    curve_vertices.insert(curve_vertices.end(), c.line.vertices.begin(), c.line.vertices.end());
    curve_offsets.push_back(static_cast<std::uint32_t>(curve_vertices.size()));
  }
  std::vector<std::uint32_t> b_vertices, b_offsets{0}, b_singular;
  for (const auto& e : m.base.b_edges) {
    b_vertices.insert(b_vertices.end(), e.line.vertices.begin(), e.line.vertices.end());
    b_offsets.push_back(static_cast<std::uint32_t>(b_vertices.size()));
    b_singular.push_back(e.singular ? 1 : 0);
  }

  summary.name = m.name;
  summary.hexes = mesh.hexes.size();
  summary.components = nc;
  summary.blocks = m.base.block_lattices.size();
  summary.singular_curves = m.info.curves.size();
  summary.b_edges = m.base.b_edges.size();
  summary.visible_components = static_cast<std::size_t>(std::count(visible.begin(), visible.end(), true));
  summary.faces = faces.hex.size();
  summary.boundary_quads = faces.boundary;

  Json j;
  j["name"] = m.name;
  j["points"] = mesh.points.size();
  j["hexes"] = mesh.hexes.size();
  j["components"] = nc;
  j["blocks"] = summary.blocks;
  j["visible_components"] = summary.visible_components;
  j["sj_min"] = m.info.quality.min;
  j["sj_mean"] = m.info.quality.mean;
  j["palette"] = component_palette(nc, neighbours);
  j["curves"] = curves;
  j["buffers"] = {{"points", buffer(q)},
                  {"hexes", buffer(hexes)},
                  {"face_hex", buffer(faces.hex)},
                  {"face_local", buffer(faces.local, true)},
                  {"face_other", buffer(faces.other)},
                  {"component", buffer(m.base.hex_component)},
                  {"block", buffer(m.base.hex_block)},
                  {"block_size", buffer(block_sizes)},
                  {"block_component", buffer(block_component)},
                  {"sj", buffer(sj)},
                  {"curve_vertices", buffer(curve_vertices)},
                  {"curve_offsets", buffer(curve_offsets)},
                  {"bedge_vertices", buffer(b_vertices)},
                  {"bedge_offsets", buffer(b_offsets)},
                  {"bedge_singular", buffer(b_singular, true)}};
  return j;
}

}  // namespace

Page_mesh prepare_page_mesh(Hex_mesh mesh, std::string name, const Stage_callback& on_stage) {
  Page_mesh p;
  p.name = std::move(name);
  p.mesh = std::move(mesh);
  p.info = analyze_mesh(p.mesh, on_stage);  // re-orients a wholly mirrored mesh first
  if (!p.info.valid) {
    p.problem = "invalid map: " + p.info.validity;
    return p;
  }
  p.base = analyze_base_complex(p.mesh, on_stage);
  if (!p.base.valid || p.base.block_lattices.size() != p.base.blocks || p.base.hex_block.size() != p.mesh.hexes.size())
    p.problem = "base-complex invariant failed: " + p.base.validity;
  return p;
}

Table1_row table1_row(const Page_mesh& input, const Page_mesh& aligned) {
  Table1_row r;
  r.hexes_before = input.mesh.hexes.size();
  r.hexes_after = aligned.mesh.hexes.size();
  r.components_before = input.base.components;
  r.components_after = aligned.base.components;
  r.ar = r.components_before ? (static_cast<double>(r.components_before) - static_cast<double>(r.components_after)) /
                                   static_cast<double>(r.components_before)
                             : 0.0;
  r.sj_before = input.info.quality;
  r.sj_after = aligned.info.quality;
  r.hausdorff_ratio = hausdorff_ratio(aligned.mesh, input.mesh);
  return r;
}

std::string page_unavailable() {
  if (detail::resource("three.min.js").empty() || detail::resource("OrbitControls.js").empty())
    return "this hexcmap was built without three.js (Debian package libjs-three, looked for in " +
           std::string(detail::three_directory) + "); install it and build again";
  return {};
}

std::string page_output_problem(const std::string& path) {
  namespace fs = std::filesystem;
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".html" && ext != ".htm") return "unknown format (a page's name ends in .html or .htm)";
  const fs::path written = io::written_path(path);
  std::error_code ec;
  if (fs::is_directory(written, ec)) return "is a directory";
  // The folder's checks are a mesh output's: the same folder, a name of its.
  const fs::path dir = written.parent_path().empty() ? fs::path(".") : written.parent_path();
  return io::output_problem((dir / ".hexcmap-page-check.vtk").string());
}

std::string page_html(const std::vector<const Page_mesh*>& meshes, const Page_options& options, Page_report* report) {
  if (meshes.empty() || meshes.size() > 2) throw std::invalid_argument("view: a page shows one mesh or a pair");
  for (const auto* m : meshes)
    if (!m->problem.empty()) throw std::invalid_argument("view: " + m->name + ": " + m->problem);
  if (const std::string why = page_unavailable(); !why.empty()) throw std::logic_error(why);
  Page_report r;
  r.three_revision = detail::three_revision;
  const Frame frame = shared_frame(meshes);
  std::string title = options.title;
  if (title.empty()) title = meshes.size() == 1 ? meshes[0]->name : meshes[0]->name + " and " + meshes[1]->name;

  Json data;
  data["title"] = title;
  data["three_revision"] = r.three_revision;
  data["frame"] = {{"origin", frame.origin}, {"extent", frame.extent}};
  data["meshes"] = Json::array();
  r.meshes.resize(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i) data["meshes"].push_back(mesh_json(*meshes[i], frame, r.meshes[i]));
  std::string numbers = summary_html(meshes);
  if (meshes.size() == 2) {
    r.table1 = table1_row(*meshes[0], *meshes[1]);
    const Table1_row& t = *r.table1;
    data["table1"] = {{"hexes_before", t.hexes_before},         {"hexes_after", t.hexes_after},
                      {"components_before", t.components_before}, {"components_after", t.components_after},
                      {"ar", t.ar},                               {"hausdorff_ratio", t.hausdorff_ratio}};
    numbers = table1_html(t) + numbers;
  }

  const std::string escaped_title = html_escape(title), json = inline_json(data);
  const std::string page = assemble(detail::resource("page.html"),
                                    {{"title", escaped_title},
                                     {"numbers", numbers},
                                     {"three-revision", r.three_revision},
                                     {"style", detail::resource("viewer.css")},
                                     {"errors", inline_script("errors.js")},
                                     {"three", inline_script("three.min.js")},
                                     {"controls", inline_script("OrbitControls.js")},
                                     {"data", json},
                                     {"viewer", inline_script("viewer.js")}});
  r.bytes = page.size();
  if (report) *report = std::move(r);
  return page;
}

Page_report write_page(const std::string& path, const std::vector<const Page_mesh*>& meshes, const Page_options& options) {
  Page_report r;
  const std::string page = page_html(meshes, options, &r);  // everything before the file is opened
  io::Atomic_file file(path);
  file.write(page);
  file.commit();
  return r;
}

std::string report_text(const Page_report& r, const std::string& output) {
  std::string t = "wrote " + output + ": " + fixed(static_cast<double>(r.bytes) / 1e6, 2) + " MB (three.js r" +
                  r.three_revision + " inlined)\n";
  for (const auto& m : r.meshes)
    t += "  " + m.name + ": " + std::to_string(m.hexes) + " hexes, " + std::to_string(m.components) + " components (" +
         std::to_string(m.visible_components) + " on the boundary), " + std::to_string(m.blocks) + " blocks, " +
         std::to_string(m.singular_curves) + " singular curves, " + std::to_string(m.b_edges) + " B-edges, " +
         std::to_string(m.boundary_quads) + " boundary quads\n";
  if (r.table1) {
    const Table1_row& x = *r.table1;
    t += "  Table 1: hexes " + std::to_string(x.hexes_before) + " -> " + std::to_string(x.hexes_after) + ", components " +
         std::to_string(x.components_before) + " -> " + std::to_string(x.components_after) + " (AR " +
         fixed(100 * x.ar, 0) + "%), scaled Jacobian mean/min " + fixed(x.sj_before.mean, 3) + "/" +
         fixed(x.sj_before.min, 3) + " -> " + fixed(x.sj_after.mean, 3) + "/" + fixed(x.sj_after.min, 3) +
         ", Hausdorff ratio " + fixed(x.hausdorff_ratio, 4) + "\n";
  }
  return t;
}

std::string report_json(const Page_report& r, const std::string& output) {
  Json j;
  j["output"] = output;
  j["bytes"] = r.bytes;
  j["three_revision"] = r.three_revision;
  Json meshes = Json::array();
  for (const auto& m : r.meshes)
    meshes.push_back({{"name", m.name}, {"hexes", m.hexes}, {"components", m.components},
                      {"visible_components", m.visible_components}, {"blocks", m.blocks},
                      {"singular_curves", m.singular_curves}, {"b_edges", m.b_edges}, {"faces", m.faces},
                      {"boundary_quads", m.boundary_quads}});
  j["meshes"] = meshes;
  if (r.table1) {
    const Table1_row& x = *r.table1;
    j["table1"] = {{"hexes_before", x.hexes_before},
                   {"hexes_after", x.hexes_after},
                   {"components_before", x.components_before},
                   {"components_after", x.components_after},
                   {"ar", x.ar},
                   {"sj_before", {{"min", x.sj_before.min}, {"mean", x.sj_before.mean}}},
                   {"sj_after", {{"min", x.sj_after.min}, {"mean", x.sj_after.mean}}},
                   {"hausdorff_ratio", x.hausdorff_ratio}};
  }
  return j.dump(2) + "\n";
}

}  // namespace hexcmap::view
