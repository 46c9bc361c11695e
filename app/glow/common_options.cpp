#include "common_options.h"

#include <iostream>

#include "core/build_info.h"

namespace glow::cli {

std::shared_ptr<CommonOptions> addCommonOptions(CLI::App& command) {
  auto options = std::make_shared<CommonOptions>();
  auto* quiet = command.add_flag_callback(
      "-q,--quiet", [options] { options->verbosity = Verbosity::Quiet; }, "Print errors only (no progress, notes or summary)");
  auto* verbose = command.add_flag_callback(
      "-v,--verbose", [options] { options->verbosity = Verbosity::Verbose; }, "Also print each stage's time and details");
  quiet->excludes(verbose);
  command.add_flag("--json", options->json,
                   "Print a machine-readable JSON summary on stdout (time, samples, files, solver flags) instead of the "
                   "summary line");
  return options;
}

Report::Report(std::string command, const CommonOptions& options)
    : command_(std::move(command)), options_(options), start_(std::chrono::steady_clock::now()) {}

void Report::note(const std::string& message) const {
  if (!quiet()) std::cerr << "glow " << command_ << ": note: " << message << "\n";
}

void Report::detail(const std::string& message) const {
  if (verbose()) std::cerr << "glow " << command_ << ": " << message << "\n";
}

void Report::summaryLine(const std::string& line) const {
  if (!quiet() && !json()) std::cout << line << "\n";
}

void Report::wrote(const std::string& path, const std::string& kind) {
  files_.push_back(Json{{"path", path}, {"kind", kind}});
}

double Report::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Report::finish() {
  finished_ = true;
  if (!json()) return;
  Json out = Json::object();
  out["command"] = command_;
  out["ok"] = true;
  out["glow_version"] = glowVersion();
  out["seconds"] = seconds();
  out["files"] = files_;
  for (auto it = summary_.begin(); it != summary_.end(); ++it) out[it.key()] = it.value();
  std::cout << out.dump(2) << "\n" << std::flush;
}

void Report::failed(const std::string& error) {
  if (!json() || finished_) return;
  finished_ = true;
  const Json out{{"command", command_}, {"ok", false}, {"glow_version", glowVersion()},
                 {"seconds", seconds()}, {"files", files_}, {"error", error}};
  std::cout << out.dump(2) << "\n" << std::flush;
}

void runReported(const std::string& command, const CommonOptions& options, const std::function<void(Report&)>& run) {
  Report report(command, options);
  try {
    run(report);
  } catch (const std::exception& e) {
    report.failed(e.what());
    throw;
  }
  report.finish();
}

Json solverFlagsJson(const StrandDiagnostics& all) {
  return Json{{"clamped", all.clamped},         {"saturated", all.saturated},   {"unstable", all.unstable},
              {"step_limit", all.stepLimit},    {"inaccurate", all.inaccurate}, {"error_estimate", all.errorEstimate},
              {"max_step_rate", all.maxStepRate}, {"steps", all.steps},         {"substeps", all.substeps},
              {"flags", describeFlags(all)}};
}

}  // namespace glow::cli
