// What the subcommands share (cli.h).
#include "cli.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

namespace hexcmap::tools {

const char* const report_hint =
    "; this is a fault of hexcmap, not of the input: please report it with the input file and the command line";

std::string fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

Loaded load(const std::string& path, const io::Read_limits& limits) {
  Loaded l;
  const auto t0 = std::chrono::steady_clock::now();
  l.mesh = io::read_mesh(path, &l.read, limits);
  l.seconds = seconds_since(t0);
  return l;
}

void add_reading_options(CLI::App& app, Reading& r) {
  app.add_option("--max-input-mib", r.max_input_mib, "refuse an input file larger than this many MiB (default 4096)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40))
      ->group("Reading");
  app.add_option("--max-input-tokens", r.limits.max_tokens,
                 "refuse an input whose sections declare more numbers than this (default 2^30)")
      ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()))
      ->group("Reading");
  app.add_flag("--split-nonmanifold", r.split_nonmanifold,
               "read a non-manifold mesh as the 3-map does: a pinched vertex or edge becomes one copy per fan of "
               "hexes (with a warning listing them), instead of an error")
      ->group("Reading");
}

CLI::App* mesh_command(CLI::App& app, const char* name, const char* what, Reading& r) {
  auto* c = app.add_subcommand(name, what);
  c->add_option("MESH", r.in, "input mesh (.mesh or .vtk)")->required();
  c->footer("Reading options (--max-input-mib, --max-input-tokens, --split-nonmanifold): see hexcmap --help.");
  return c;
}

void add_report_flags(CLI::App* c, Reading& r) {
  c->add_flag("--json", r.json, "print JSON instead of text")->group("Output");
  c->add_flag("--progress", r.progress, "print each stage on stderr as it starts")->group("Output");
}

int report(bool json, const Json& j, const std::function<void(std::ostream&)>& text, const std::string& failure,
           Exit code) {
  if (json)
    std::cout << j.dump(2) << "\n";
  else
    text(std::cout);
  if (failure.empty()) return ok;
  std::cerr << "hexcmap: " << failure << (code == internal ? report_hint : "") << "\n";
  return code;
}

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return "not a number: " + text;
        } catch (const std::exception&) {
          return "not a number: " + text;
        }
        if (!std::isfinite(v) || v < lo || v > hi)
          return "must be a finite number in [" + fixed(lo, 2) + ", " + (std::isinf(hi) ? "inf" : fixed(hi, 2)) +
                 "], not " + text;
        return {};
      },
      "FINITE in [" + fixed(lo, 0) + ", " + (std::isinf(hi) ? std::string("inf") : fixed(hi, 0)) + "]");
}

CLI::Option* add_feature_angle(CLI::App* c, double& degrees) {
  return c->add_option("--feature-angle", degrees,
                "dihedral angle (degrees) above which a boundary edge is a feature (default 35)")
      ->check(finite_in(0, 180));
}

CLI::Validator whole_in(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        std::int64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc::result_out_of_range) return "out of range: " + text;
        if (ec != std::errc{} || end != text.data() + text.size()) return "not a whole number: " + text;
        if (v < lo || v > hi) return "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " + text;
        return {};
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

int check_outputs(const std::vector<std::string>& inputs, const std::vector<std::pair<std::string, const char*>>& outputs,
                  bool force, std::string (*output_problem)(const std::string&)) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [path, what] = outputs[i];
    if (const std::string problem = output_problem(path); !problem.empty()) {
      std::cerr << "hexcmap: cannot write " << what << " '" << path << "': " << problem << "\n";
      return usage;
    }
    if (force) continue;
    for (const auto& in : inputs)
      if (io::same_file(path, in)) {
        std::cerr << "hexcmap: " << what << " '" << path << "' is the input '" << in
                  << "'; give another name, or --force to replace it\n";
        return usage;
      }
    for (std::size_t k = 0; k < i; ++k)
      if (io::same_file(path, outputs[k].first)) {
        std::cerr << "hexcmap: " << what << " '" << path << "' is also " << outputs[k].second
                  << "; give another name, or --force to write the second over the first\n";
        return usage;
      }
  }
  return ok;
}

}  // namespace hexcmap::tools
