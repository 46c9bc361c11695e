#pragma once
// Options every `glow` subcommand shares, in one place: --quiet, --verbose and --json (issue 14),
// and what a subcommand says through them (Report). A new shared option goes here, so every
// subcommand gets it by calling addCommonOptions.
//
//   default    progress and notes on stderr, a one-line human summary on stdout
//   --quiet    errors only (stderr); the summary line is not printed
//   --verbose  also each stage's time and details (stderr)
//   --json     stdout holds exactly one JSON object, the final summary (docs/cli.md "--json"):
//              {"command", "ok", "seconds", "files": [{"path", "kind"}], ...the command's own keys};
//              on failure {"command", "ok": false, "error"} and the exit code as usual
#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "discharge/diagnostics.h"
#include "core/json_reader.h"

namespace glow::cli {

enum class Verbosity { Quiet, Normal, Verbose };

struct CommonOptions {
  Verbosity verbosity = Verbosity::Normal;
  bool json = false;
};

// Adds the shared options to `command`; the returned options are filled in by parsing.
std::shared_ptr<CommonOptions> addCommonOptions(CLI::App& command);

// What one run of a subcommand tells the user, by the rules above (made by runReported).
class Report {
 public:
  Report(std::string command, const CommonOptions& options);
  Report(const Report&) = delete;
  Report& operator=(const Report&) = delete;

  bool quiet() const { return options_.verbosity == Verbosity::Quiet; }
  bool verbose() const { return options_.verbosity == Verbosity::Verbose; }
  bool json() const { return options_.json; }
  // Progress bars and lines are drawn unless --quiet.
  bool showProgress() const { return !quiet(); }

  void note(const std::string& message) const;    // stderr, "glow <command>: note: ...", unless --quiet
  void detail(const std::string& message) const;  // stderr, only with --verbose
  // The human summary (stdout), unless --quiet or --json.
  void summaryLine(const std::string& line) const;
  // A file the run wrote ("exr", "png", "csv", ...): listed in the JSON summary.
  void wrote(const std::string& path, const std::string& kind);
  // The command's own keys of the JSON summary.
  Json& summary() { return summary_; }
  // Seconds since the report was made (the run started).
  double seconds() const;
  // With --json: the summary of a successful run, or of a failed one, on stdout.
  void finish();
  void failed(const std::string& error);

 private:
  std::string command_;
  CommonOptions options_;
  Json summary_ = Json::object();
  Json files_ = Json::array();
  std::chrono::steady_clock::time_point start_;
  bool finished_ = false;
};

// Runs one subcommand with its report: the JSON summary at the end, or the failure summary when
// `run` throws (the error itself still reaches main, which prints it and sets the exit code).
void runReported(const std::string& command, const CommonOptions& options, const std::function<void(Report&)>& run);

// The solver flags of a whole glow field as JSON: {"clamped", "saturated", "unstable",
// "step_limit", "inaccurate", "error_estimate", "max_step_rate", "steps", "substeps", "flags"}.
Json solverFlagsJson(const StrandDiagnostics& all);

}  // namespace glow::cli
