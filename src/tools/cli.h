// tools/cli.h -- what the subcommands of the hexcmap tool share: exit
// codes, reading a mesh with the reader's options, option validators, the
// output rules, printing a report as text or JSON.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hexcmap/core/stopwatch.h"
#include "hexcmap/io/io.h"

namespace hexcmap::tools {

using Json = nlohmann::ordered_json;

/// The tool's exit codes: 0 success; 1 bad input (unreadable file, not a
/// manifold hex mesh); 2 usage error (bad arguments, an output path that
/// cannot be written or would overwrite an input), found before any work;
/// 3 internal error (a check of hexcmap's own failed on an input it
/// accepted); 4 the system refused (an output could not be written after
/// all, memory ran out).
enum Exit : int { ok = 0, bad_input = 1, usage = 2, internal = 3, refused = 4 };

/// Appended to the message of an internal error.
extern const char* const report_hint;

/// `v` with `digits` digits after the point.
std::string fixed(double v, int digits = 4);

/// A mesh as read, with the reader's report and its time.
struct Loaded {
  Hex_mesh mesh;
  io::Read_report read;
  double seconds = 0;
};

/// \throws io::Input_error as io::read_mesh does.
Loaded load(const std::string& path, const io::Read_limits& limits);

/// The reading options (of the tool, for every command that reads a mesh)
/// and those every such command has.
struct Reading {
  std::string in;
  bool json = false, progress = false, split_nonmanifold = false;
  io::Read_limits limits;
  std::uint64_t max_input_mib = io::Read_limits{}.max_bytes >> 20;
};

/// The reader's limits and --split-nonmanifold as options of the tool
/// itself, group "Reading": given before or after the subcommand (its
/// subcommands must fall through to `app`).
void add_reading_options(CLI::App& app, Reading& r);

/// A subcommand reading one mesh: MESH (its other options follow, then
/// add_report_flags).
CLI::App* mesh_command(CLI::App& app, const char* name, const char* what, Reading& r);

/// --json and --progress, group "Output".
void add_report_flags(CLI::App* c, Reading& r);

/// Prints the JSON or the text of a report; a non-empty `failure` goes to
/// stderr and gives the exit status `code`.
int report(bool json, const Json& j, const std::function<void(std::ostream&)>& text, const std::string& failure,
           Exit code = internal);

/// A finite number in [lo, hi] (CLI::Range lets NaN through).
CLI::Validator finite_in(double lo, double hi);

/// A whole number in [lo, hi], written in digits (CLI11 would let a number
/// beyond the type's range through).
CLI::Validator whole_in(std::int64_t lo, std::int64_t hi);

/// --feature-angle of the commands that detect boundary features.
CLI::Option* add_feature_angle(CLI::App* c, double& degrees);

/// The output rules, for every command, before any work: the format follows
/// the extension (.mesh or .vtk); the directory must take a new file; an
/// output must not be an input or another output unless `force`.  Prints
/// the problem and returns `usage`, or returns `ok`.
int check_outputs(const std::vector<std::string>& inputs, const std::vector<std::pair<std::string, const char*>>& outputs,
                  bool force, std::string (*output_problem)(const std::string&) = io::output_problem);

}  // namespace hexcmap::tools
