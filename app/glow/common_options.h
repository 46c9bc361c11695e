#pragma once
// Options every `glow` subcommand shares, declared once so they read and behave the same
// everywhere: --quiet, --verbose and --json and what a subcommand says through them (Report,
// issue 14); --set edits of the preset (issue 12); and --spp/--time/--resolution of the commands
// that render. A new shared option goes here.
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
#include <optional>
#include <string>
#include <vector>

#include "core/json_reader.h"
#include "discharge/diagnostics.h"
#include "io/preset_edit.h"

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


// `--set /json/pointer=VALUE`, repeatable, on every subcommand that reads a preset: each edit is
// applied in order after the preset is read (before the subcommand's own options, which win) and
// validated exactly like a load (io/preset_edit.h), so a bad one names the pointer, the JSON path
// and the allowed range.
struct PresetEditOptions {
  std::vector<std::string> assignments;
  std::vector<PresetEdit> edits() const;
};
void addPresetEditOption(CLI::App& cmd, PresetEditOptions& options);

// How long to render and how big: --spp, --time, --resolution (glow render and glow wedge).
struct RenderQualityOptions {
  std::optional<int64_t> spp;
  std::optional<double> seconds;
  std::string resolution;  // WxH, empty: the preset's
  // Applies --resolution to `scene` and returns the target samples per pixel: --spp, else the
  // preset's render.spp, except that --time alone renders until the time is up (2^20 at most).
  int64_t apply(Scene& scene) const;
};
void addRenderQualityOptions(CLI::App& cmd, RenderQualityOptions& options);

}  // namespace glow::cli
