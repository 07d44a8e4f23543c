// tools/table.h -- `hexcmap table`: the paper's Table 1, one row per mesh.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace hexcmap::tools {

/// The `table` subcommand: runs `hexcmap align --json` on each mesh, as a
/// child process of this same executable (at most `-j N` at once), and prints
/// one row per mesh with the columns of Table 1 of Gao, Deng, Chen 2015
/// (hexes, candidates, scaled Jacobian mean/min before and after, components
/// before and after, AR) and the checks beside them (inverted hexes, Hausdorff
/// ratio, time): text, `--csv`, `--markdown` or `--json`, with `--paper` the
/// paper's own row under each of its models.  A mesh whose align fails gets a
/// failed row with the align's message; the other rows still print.  Nothing
/// is written but stdout and stderr: the aligned meshes go to a temporary
/// folder that is removed, also on SIGINT / SIGTERM / SIGHUP / SIGQUIT.
class Table_command {
 public:
  /// Adds `table` to `app`.  Every option of `align` (but its input, output,
  /// --json, --progress, --paraview and --force) becomes an option of `table`
  /// with the same names, help text and validators, passed to each align as
  /// given, so that the two commands never drift apart (an align option named
  /// like one of table's own, -j, -q, --csv, ..., is left out).  The
  /// options of `app` in group "Reading" that were given are passed too.
  /// \pre `align` is the `align` subcommand of `app`, with all its options added.
  Table_command(CLI::App& app, CLI::App& align);
  Table_command(const Table_command&) = delete;
  Table_command& operator=(const Table_command&) = delete;

  /// Whether `table` was the subcommand given.
  /// \pre `app` has parsed the command line.
  bool chosen() const { return command_->parsed(); }

  /// Runs the aligns and prints the table.  Exit status: 0 when every align
  /// succeeded; 2 when align refuses the options passed to it (nothing
  /// printed on stdout); 4 when no temporary folder can be made; otherwise the
  /// largest exit status of the aligns that failed (1 bad input, 3 internal,
  /// 4 refused; a child ended by a signal counts as 3, by SIGKILL as 4).
  /// \pre chosen()
  int run() const;

 private:
  struct Passed_option {
    CLI::Option* option;
    std::string name;  // as given to align: its first long name, else its short one
    bool flag;
  };

  CLI::App* command_ = nullptr;
  std::vector<std::string> meshes_;
  int jobs_ = 1;
  bool json_ = false, csv_ = false, markdown_ = false, paper_ = false, quiet_ = false;
  std::vector<Passed_option> passed_;
};

}  // namespace hexcmap::tools
