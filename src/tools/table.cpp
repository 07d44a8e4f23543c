// `hexcmap table`: each mesh's align in a child process of this executable,
// the rows of the paper's Table 1 from their JSON reports.
#include "table.h"

#include "cli.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace hexcmap::tools {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int max_jobs = 256;

/// align's options that are not passed: table gives the output and --json
/// itself, and the others would write files or stderr lines nobody reads.
const std::vector<std::string> not_passed = {"--output", "--json", "--progress", "--paraview", "--force", "--help"};

/// The signals that end a run early (their children stopped, the folder removed).
constexpr int stop_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

/// The bytes of a file ("" when it cannot be read).
std::string contents(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// A fresh folder in the system's temporary directory; removed, with what it
/// holds, by remove() or when it goes out of scope.
class Temp_folder {
 public:
  /// \throws std::system_error or std::filesystem::filesystem_error if it cannot be made.
  Temp_folder() {
    std::string name = (std::filesystem::temp_directory_path() / "hexcmap-table-XXXXXX").string();
    if (::mkdtemp(name.data()) == nullptr) throw std::system_error(errno, std::generic_category(), name);
    path_ = name;
  }
  Temp_folder(const Temp_folder&) = delete;
  Temp_folder& operator=(const Temp_folder&) = delete;
  ~Temp_folder() { remove(); }

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  void remove() noexcept {
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
    path_.clear();
  }

 private:
  std::filesystem::path path_;
};

/// While it lives, SIGCHLD and the stop signals (but those ignored, as nohup
/// leaves SIGHUP) are blocked and taken by wait(), so that a signal between
/// two checks is never lost.
class Blocked_signals {
 public:
  Blocked_signals() {
    ::sigemptyset(&set_);
    ::sigaddset(&set_, SIGCHLD);
    for (const int sig : stop_signals) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler != SIG_IGN) ::sigaddset(&set_, sig);
    }
    ::pthread_sigmask(SIG_BLOCK, &set_, &old_);
  }
  Blocked_signals(const Blocked_signals&) = delete;
  Blocked_signals& operator=(const Blocked_signals&) = delete;
  ~Blocked_signals() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

  /// The next of the signals within about a second (SIGCHLD may be missed:
  /// the caller polls its children after each wait), or 0.
  int wait() const {
    const timespec second{1, 0};
    const int sig = ::sigtimedwait(&set_, nullptr, &second);
    return sig < 0 ? 0 : sig;
  }

  /// Ends the process by `sig` as its default action would.
  [[noreturn]] void die_by(int sig) const {
    ::signal(sig, SIG_DFL);
    ::pthread_sigmask(SIG_SETMASK, &old_, nullptr);
    ::raise(sig);
    std::_Exit(128 + sig);
  }

 private:
  sigset_t set_{}, old_{};
};

/// One mesh's align, run as a child process.
struct Run {
  std::string mesh, model;  // the file as given; the table's name for it
  pid_t pid = -1;
  Clock::time_point start;
  double wall_seconds = 0;
  int exit_status = -1;  // the child's, or the one that stands for how it ended
  std::string error;     // why it failed ("" if it did not)
  std::string out, err;  // the child's stdout and stderr
  Json report;           // its JSON report (null without one)
};

/// Starts this executable with `argv` (argv[0] included), its stdin from
/// /dev/null, stdout and stderr into the named files, no signal blocked.
/// \returns the child's pid, or -1 with `problem` set.
pid_t spawn(const std::vector<std::string>& argv, const std::string& out, const std::string& err, std::string& problem) {
  posix_spawn_file_actions_t files;
  posix_spawnattr_t attributes;
  ::posix_spawn_file_actions_init(&files);
  ::posix_spawnattr_init(&attributes);
  ::posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  ::posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  sigset_t none;
  ::sigemptyset(&none);
  ::posix_spawnattr_setsigmask(&attributes, &none);
  ::posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  // /proc/self/exe: the very binary that runs, even if its file was replaced since.
  const int e = ::posix_spawn(&pid, "/proc/self/exe", &files, &attributes, args.data(), environ);
  ::posix_spawn_file_actions_destroy(&files);
  ::posix_spawnattr_destroy(&attributes);
  if (e == 0) return pid;
  problem = std::string("cannot start align: ") + std::strerror(e);
  return -1;
}

/// The line of a child's stderr that says why it failed: the first
/// "hexcmap: ..." line that is not a warning (without the prefix), else its
/// first non-empty line.
std::string failure_line(const std::string& err) {
  std::istringstream lines(err);
  std::string line, first;
  const std::string prefix = "hexcmap: ";
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    if (first.empty()) first = line;
    if (line.rfind(prefix, 0) == 0 && line.rfind(prefix + "warning: ", 0) != 0) return line.substr(prefix.size());
  }
  return first;
}

/// Reads what a finished child left, and its status `st` (from waitpid), into `r`.
void collect(Run& r, int st) {
  r.wall_seconds = seconds_since(r.start);
  if (WIFEXITED(st)) {
    r.exit_status = WEXITSTATUS(st);
    if (r.exit_status != ok) r.error = failure_line(r.err);
    if (r.exit_status != ok && r.error.empty()) r.error = "align exited with status " + std::to_string(r.exit_status);
  } else {
    const int sig = WTERMSIG(st);
    r.exit_status = sig == SIGKILL ? refused : internal;  // SIGKILL: most likely the kernel, out of memory
    const char* name = ::sigabbrev_np(sig);
    r.error = std::string("align ended by signal ") + (name ? std::string("SIG") + name : std::to_string(sig));
  }
  r.report = Json::parse(r.out, nullptr, false);
  if (r.report.is_discarded() || !r.report.is_object()) r.report = nullptr;
  if (r.exit_status == ok && r.report.is_null()) {
    r.exit_status = internal;
    r.error = "align printed no JSON report";
  }
}

/// The mesh's name in the table: its file name without the extension.
std::string model_of(const std::string& mesh) {
  const std::string stem = std::filesystem::path(mesh).stem().string();
  return stem.empty() ? mesh : stem;
}

// ---- the rows ---------------------------------------------------------------

/// The value at `pointer` of a run's report (null when absent).
Json at(const Run& r, const char* pointer) {
  const Json::json_pointer p(pointer);
  return r.report.is_object() && r.report.contains(p) ? r.report.at(p) : Json();
}

/// `v` as text: a count as it is, a number with `digits` decimals, "-" when absent.
std::string shown(const Json& v, int digits = 0) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer() || v.is_number_unsigned() || v.is_boolean()) return v.dump();
  if (v.is_number()) return fixed(v.get<double>(), digits);
  return "-";
}

std::string joined(const Run& r, const char* a, const char* b, const char* between, int digits = 0) {
  return shown(at(r, a), digits) + between + shown(at(r, b), digits);
}

/// A column of the text and Markdown tables.
struct Column {
  const char* header;
  std::function<std::string(const Run&)> cell;
};

/// Table 1's columns (|H|, |m|, S. J., |B_C|, AR), then the checks.
const std::vector<Column>& columns() {
  static const std::vector<Column> c = {
      {"model", [](const Run& r) { return r.model; }},
      {"hexes before -> after", [](const Run& r) { return joined(r, "/hexes_before", "/hexes_after", " -> "); }},
      {"candidates", [](const Run& r) { return shown(at(r, "/candidates_at_start")); }},
      {"removed", [](const Run& r) { return shown(at(r, "/candidates_removed")); }},
      {"S.J. mean/min before", [](const Run& r) { return joined(r, "/sj_before/mean", "/sj_before/min", "/", 3); }},
      {"S.J. mean/min after", [](const Run& r) { return joined(r, "/sj_after/mean", "/sj_after/min", "/", 3); }},
      {"components before -> after",
       [](const Run& r) { return joined(r, "/components_before", "/components_after", " -> "); }},
      {"AR",
       [](const Run& r) {
         const Json ar = at(r, "/ar");
         return ar.is_number() ? fixed(100 * ar.get<double>(), 0) + "%" : "-";
       }},
      {"inverted", [](const Run& r) { return shown(at(r, "/inverted_after")); }},
      {"Hausdorff", [](const Run& r) { return shown(at(r, "/hausdorff_ratio"), 4); }},
      {"seconds", [](const Run& r) { return r.wall_seconds < 0 ? "-" : fixed(r.wall_seconds, 1); }},
  };
  return c;
}

/// Table 1 of the paper, its rows of the Li et al. 2012 inputs (marked †), by
/// the model's file name; hexes as printed there (in thousands, rounded).
struct Paper_row {
  const char* model;
  const char *hexes_before, *hexes_after;
  int removed;
  double sj_mean_before, sj_min_before, sj_mean_after, sj_min_after;
  int components_before, components_after;
  double ar;
};
constexpr Paper_row paper_rows[] = {
    {"fandisk", ".4k", ".8k", 3, .936, .609, .940, .413, 49, 30, .39},
    {"bone", "3k", "9k", 6, .930, .620, .924, .577, 87, 48, .45},
    {"rod", "6k", "7k", 1, .947, .658, .937, .527, 66, 33, .50},
    {"hanger", "5k", "9k", 1, .964, .599, .950, .448, 60, 41, .32},
    {"joint", "18k", "18k", 4, .984, .729, .983, .724, 83, 59, .29},
    {"sculpture-a", "24k", "24k", 6, .961, .689, .890, .426, 51, 16, .69},
    {"impeller", "11k", "19k", 8, .924, .185, .925, .238, 944, 399, .58},
    {"rockerarm", "11k", "18k", 9, .866, .209, .862, .145, 578, 291, .50},
    {"fertility", "14k", "28k", 7, .911, .351, .880, .300, 1352, 934, .31},
    {"sculpture-b", "6k", "6k", 0, .892, .055, .889, .049, 51, 51, 0},
    {"bunny", "134k", "96k", 2, .940, .293, .930, .276, 259, 184, .29},
};

/// The paper's row of `model` (case aside) in the keys of align's report, or null.
Json paper_row(const std::string& model) {
  std::string key = model;
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const Paper_row& p : paper_rows)
    if (key == p.model)
      return {{"hexes_before", p.hexes_before},
              {"hexes_after", p.hexes_after},
              {"candidates_removed", p.removed},
              {"sj_before", {{"mean", p.sj_mean_before}, {"min", p.sj_min_before}}},
              {"sj_after", {{"mean", p.sj_mean_after}, {"min", p.sj_min_after}}},
              {"components_before", p.components_before},
              {"components_after", p.components_after},
              {"ar", p.ar}};
  return nullptr;
}

/// The rows to show: each run, and with `paper` the paper's row of its model
/// under it (as a run without time, named "MODEL (paper)").
std::vector<Run> shown_rows(const std::vector<Run>& runs, bool paper) {
  std::vector<Run> rows;
  for (const Run& r : runs) {
    rows.push_back(r);
    if (!paper) continue;
    if (Json p = paper_row(r.model); !p.is_null()) {
      Run& q = rows.emplace_back();
      q.model = r.model + " (paper)";
      q.wall_seconds = -1;
      q.report = std::move(p);
    }
  }
  return rows;
}

std::string failure_cell(const Run& r) {
  return "failed (exit " + std::to_string(r.exit_status) + "): " + r.error;
}

/// Columns padded to their widest cell, the model's to the left, the numbers'
/// to the right; a failed row's message runs on after its model.
void print_text(std::ostream& o, const std::vector<Run>& runs) {
  const auto& cols = columns();
  std::vector<std::size_t> width(cols.size());
  std::vector<std::vector<std::string>> cells;
  for (std::size_t k = 0; k < cols.size(); ++k) width[k] = std::strlen(cols[k].header);
  for (const Run& r : runs) {
    cells.emplace_back();
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (k > 0 && !r.error.empty()) break;
      cells.back().push_back(cols[k].cell(r));
      width[k] = std::max(width[k], cells.back().back().size());
    }
  }
  const auto line = [&](const std::vector<std::string>& row) {
    std::string s;
    for (std::size_t k = 0; k < row.size(); ++k) {
      const std::string pad(width[k] - std::min(width[k], row[k].size()), ' ');
      s += k == 0 ? row[k] + pad : "  " + pad + row[k];
    }
    return s;
  };
  std::vector<std::string> header;
  for (const auto& c : cols) header.push_back(c.header);
  o << line(header) << "\n";
  for (std::size_t i = 0; i < runs.size(); ++i)
    o << line(cells[i]) << (runs[i].error.empty() ? "" : "  " + failure_cell(runs[i])) << "\n";
}

std::string markdown_cell(std::string s) {
  for (std::size_t p = 0; (p = s.find('|', p)) != std::string::npos; p += 2) s.replace(p, 1, "\\|");
  return s;
}

void print_markdown(std::ostream& o, const std::vector<Run>& runs) {
  const auto& cols = columns();
  std::string header = "|", rule = "|";
  for (std::size_t k = 0; k < cols.size(); ++k) {
    header += std::string(" ") + cols[k].header + " |";
    rule += k == 0 ? "---|" : "---:|";
  }
  o << header << "\n" << rule << "\n";
  for (const Run& r : runs) {
    o << "| " << markdown_cell(r.model) << " |";
    if (!r.error.empty()) {
      o << " " << markdown_cell(failure_cell(r)) << " |";
      for (std::size_t k = 2; k < cols.size(); ++k) o << " |";
    } else {
      for (std::size_t k = 1; k < cols.size(); ++k) o << " " << cols[k].cell(r) << " |";
    }
    o << "\n";
  }
}

/// The CSV columns, and where each row's value comes from.
const std::vector<std::pair<const char*, const char*>> csv_fields = {
    {"hexes_before", "/hexes_before"},
    {"hexes_after", "/hexes_after"},
    {"candidates_at_start", "/candidates_at_start"},
    {"candidates_removed", "/candidates_removed"},
    {"sj_mean_before", "/sj_before/mean"},
    {"sj_min_before", "/sj_before/min"},
    {"sj_mean_after", "/sj_after/mean"},
    {"sj_min_after", "/sj_after/min"},
    {"components_before", "/components_before"},
    {"components_after", "/components_after"},
    {"ar", "/ar"},
    {"inverted_after", "/inverted_after"},
    {"hausdorff_ratio", "/hausdorff_ratio"},
    {"singularity_preserved", "/singularity_preserved"},
    {"align_seconds", "/seconds"},
};

/// RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void print_csv(std::ostream& o, const std::vector<Run>& runs) {
  o << "model,file,status,exit_status";
  for (const auto& [name, pointer] : csv_fields) o << "," << name;
  o << ",wall_seconds,error\n";
  for (const Run& r : runs) {
    o << csv_field(r.model) << "," << csv_field(r.mesh) << "," << (r.error.empty() ? "ok" : "failed") << ","
      << r.exit_status;
    for (const auto& [name, pointer] : csv_fields) {
      const Json v = at(r, pointer);
      o << "," << (v.is_null() ? "" : v.dump());  // numbers in full: what align printed
    }
    o << "," << fixed(r.wall_seconds, 3) << "," << csv_field(r.error) << "\n";
  }
}

/// The report keys each JSON row takes from its align report.
const char* const json_fields[] = {"hexes_before",      "hexes_after",      "candidates_at_start", "candidates_removed",
                                   "sj_before",         "sj_after",         "components_before",   "components_after",
                                   "ar",                "inverted_after",   "hausdorff_ratio",     "singularity_preserved",
                                   "seconds"};

Json table_json(const std::vector<Run>& runs, const std::vector<std::string>& passed, int jobs, double seconds,
               bool paper) {
  Json rows = Json::array();
  for (const Run& r : runs) {
    Json row;
    row["model"] = r.model;
    row["file"] = r.mesh;
    row["status"] = r.error.empty() ? "ok" : "failed";
    row["exit_status"] = r.exit_status;
    if (!r.error.empty()) row["error"] = r.error;
    for (const char* key : json_fields)
      if (r.report.is_object() && r.report.contains(key)) row[key] = r.report[key];
    row["wall_seconds"] = r.wall_seconds;
    if (paper) row["paper"] = paper_row(r.model);
    row["align"] = r.report;
    rows.push_back(std::move(row));
  }
  return {{"align_options", passed}, {"jobs", jobs}, {"seconds", seconds}, {"rows", std::move(rows)}};
}

/// Gives `to` the validators of `from` (CLI11 lists them by index only, and
/// throws past the last).
void copy_validators(CLI::Option& from, CLI::Option& to) {
  for (int i = 0;; ++i) {
    const CLI::Validator* v = nullptr;
    try {
      v = from.get_validator(i);
    } catch (const CLI::OptionNotFound&) {
      return;
    }
    to.check(*v);
  }
}

}  // namespace

Table_command::Table_command(CLI::App& app, CLI::App& align) {
  command_ = app.add_subcommand("table",
                                "run align on each mesh (-j N at once) and print the paper's Table 1: hexes, "
                                "candidates, scaled Jacobian, components, AR, with inverted hexes, Hausdorff ratio "
                                "and time; the align options below are passed to each align");
  command_->add_option("MESH", meshes_, "input meshes (.mesh or .vtk), one row each")->required();
  command_->add_option("-j,--jobs", jobs_, "run N aligns at once (default 1)")->check(whole_in(1, max_jobs));
  auto* json = command_->add_flag("--json", json_, "print JSON: the rows, each with its align's whole report");
  auto* csv = command_->add_flag("--csv", csv_, "print CSV: a header line, then one line per mesh");
  auto* markdown = command_->add_flag("--markdown", markdown_, "print a Markdown table (the README's)");
  json->excludes(csv)->excludes(markdown);
  csv->excludes(markdown);
  command_->add_flag("--paper", paper_,
                     "under each model of the paper's Table 1 (by file name: fandisk, bone, rod, hanger, joint, "
                     "sculpture-A, impeller, rockerarm, fertility, sculpture-B, bunny; the Li et al. 2012 inputs), "
                     "the paper's row (JSON: each row's \"paper\")")
      ->excludes(csv);
  command_->add_flag("-q,--quiet", quiet_, "no progress lines on stderr");

  for (CLI::Option* o : align.get_options()) {
    if (!o->nonpositional()) continue;
    const auto& longs = o->get_lnames();
    const auto& shorts = o->get_snames();
    std::vector<std::string> names;
    for (const auto& s : shorts) names.push_back("-" + s);
    for (const auto& l : longs) names.push_back("--" + l);
    const auto taken = [&](const std::string& n) {
      return std::find(not_passed.begin(), not_passed.end(), n) != not_passed.end() ||
             command_->get_option_no_throw(n) != nullptr;  // one of table's own
    };
    if (std::any_of(names.begin(), names.end(), taken)) continue;
    std::string spec;
    for (const auto& n : names) spec += (spec.empty() ? "" : ",") + n;
    const std::string& what = o->get_description();
    const bool flag = o->get_expected_max() == 0;
    CLI::Option* copy = flag ? command_->add_flag(spec, what) : command_->add_option(spec, what);
    if (!flag) copy->expected(o->get_expected_min(), o->get_expected_max());
    copy->multi_option_policy(o->get_multi_option_policy());
    copy_validators(*o, *copy);
    const std::string type = o->get_type_name();  // "UINT:validator ...": the copy adds its own validators
    copy->type_name(type.substr(0, type.find(':')));
    copy->group("Options passed to align");
    passed_.push_back({copy, names.back(), flag});
  }
}

int Table_command::run() const {
  std::vector<std::string> passed;
  // The tool's reading options given (before or after `table`) go to each align too.
  for (const CLI::Option* o : command_->get_parent()->get_options()) {
    if (o->get_group() != "Reading" || o->count() == 0) continue;
    passed.push_back("--" + o->get_lnames().front());
    if (o->get_expected_max() != 0)
      for (const auto& v : o->reduced_results()) passed.push_back(v);
  }
  // Each align's threads: the tool's --threads, else the cores shared by
  // the aligns running at once (more would have them compete for cores).
  if (const CLI::Option* t = command_->get_parent()->get_option_no_throw("--threads"); t && t->count() > 0) {
    passed.push_back("--threads");
    passed.push_back(t->reduced_results().front());
  } else if (jobs_ > 1) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    passed.push_back("--threads");
    passed.push_back(std::to_string(std::max(1u, cores / static_cast<unsigned>(jobs_))));
  }
  for (const Passed_option& p : passed_) {
    if (p.option->count() == 0) continue;
    passed.push_back(p.name);
    if (!p.flag)
      for (const auto& v : p.option->reduced_results()) passed.push_back(v);
  }
  const auto t0 = Clock::now();
  const auto say = [&](const std::string& line) {
    if (!quiet_) std::cerr << line << "\n";
  };

  std::vector<Run> runs(meshes_.size());
  for (std::size_t i = 0; i < runs.size(); ++i) runs[i].mesh = meshes_[i], runs[i].model = model_of(meshes_[i]);
  std::optional<Temp_folder> made;
  try {
    made.emplace();
  } catch (const std::exception& e) {
    std::cerr << "hexcmap: table: no folder for the aligned meshes ($TMPDIR or /tmp): " << e.what() << "\n";
    return refused;
  }
  const Temp_folder& folder = *made;
  {
    const Blocked_signals signals;
    std::vector<std::size_t> running;
    std::size_t next = 0, finished = 0;
    const std::string total = std::to_string(runs.size());
    const auto done = [&](const Run& r) {
      ++finished;
      const std::string head = "[" + std::to_string(finished) + "/" + total + "] " +
                               std::filesystem::path(r.mesh).filename().string();
      if (r.error.empty())
        say(head + " done in " + fixed(r.wall_seconds, 1) + " s: " +
            joined(r, "/components_before", "/components_after", " -> ") + " components");
      else
        say(head + " failed in " + fixed(r.wall_seconds, 1) + " s: " + r.error);
    };
    const auto stop_all = [&](int sig) {
      for (const std::size_t i : running) ::kill(runs[i].pid, sig);
      for (const std::size_t i : running) ::waitpid(runs[i].pid, nullptr, 0);
      running.clear();
    };
    say("[hexcmap] table: " + total + (runs.size() == 1 ? " mesh, " : " meshes, ") + std::to_string(jobs_) +
        " at once");
    while (finished < runs.size()) {
      while (running.size() < static_cast<std::size_t>(jobs_) && next < runs.size()) {
        Run& r = runs[next];
        const std::string id = std::to_string(next++);
        std::vector<std::string> argv = {"hexcmap", "align", "--json", "-o", folder.file(id + ".mesh")};
        argv.insert(argv.end(), passed.begin(), passed.end());
        argv.push_back("--");  // a mesh named "-x.mesh" is a mesh, not an option
        argv.push_back(r.mesh);
        r.start = Clock::now();
        r.pid = spawn(argv, folder.file(id + ".out"), folder.file(id + ".err"), r.error);
        if (r.pid < 0) {
          r.exit_status = refused;
          done(r);
        } else {
          running.push_back(&r - runs.data());
        }
      }
      if (running.empty()) continue;
      const int sig = signals.wait();
      if (sig != 0 && sig != SIGCHLD) {  // stopped from outside: stop the children, leave nothing behind
        stop_all(SIGTERM);
        made->remove();
        signals.die_by(sig);
      }
      for (auto it = running.begin(); it != running.end();) {
        Run& r = runs[*it];
        int st = 0;
        if (::waitpid(r.pid, &st, WNOHANG) != r.pid) {
          ++it;
          continue;
        }
        it = running.erase(it);
        const std::string id = std::to_string(&r - runs.data());
        r.out = contents(folder.file(id + ".out"));
        r.err = contents(folder.file(id + ".err"));
        std::error_code ignored;
        for (const char* ext : {".out", ".err", ".mesh"}) std::filesystem::remove(folder.file(id + ext), ignored);
        collect(r, st);
        if (r.exit_status == usage) {  // the options, not this mesh: every align would say the same
          stop_all(SIGTERM);
          std::cerr << "hexcmap: table: align refuses the options passed to it: " << r.error << "\n";
          return usage;
        }
        done(r);
      }
    }
  }

  const double seconds = seconds_since(t0);
  if (json_)
    std::cout << table_json(runs, passed, jobs_, seconds, paper_).dump(2) << "\n";
  else if (csv_)
    print_csv(std::cout, runs);
  else if (markdown_)
    print_markdown(std::cout, shown_rows(runs, paper_));
  else
    print_text(std::cout, shown_rows(runs, paper_));
  int status = ok;
  std::size_t failed = 0;
  for (const Run& r : runs)
    if (!r.error.empty()) ++failed, status = std::max(status, r.exit_status);
  say("[hexcmap] table: " + std::to_string(runs.size() - failed) + " of " + std::to_string(runs.size()) +
      " aligned in " + fixed(seconds, 1) + " s" + (failed ? ", " + std::to_string(failed) + " failed" : ""));
  return status;
}

}  // namespace hexcmap::tools
