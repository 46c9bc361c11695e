#include "common_options.h"

#include <iostream>

#include "common/cli_values.h"
#include "core/build_info.h"
#include "number_options.h"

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


std::vector<PresetEdit> PresetEditOptions::edits() const {
  std::vector<PresetEdit> out;
  for (const std::string& a : assignments) out.push_back(parsePresetEdit(a));
  return out;
}

void addPresetEditOption(CLI::App& cmd, PresetEditOptions& options) {
  cmd.add_option("--set", options.assignments,
                 "Edit the preset: POINTER=VALUE with a JSON pointer, e.g. /discharge/alpha0=30 or "
                 "/discharge/solver/integrator=rk4 (repeatable; validated like a load)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

int64_t RenderQualityOptions::apply(Scene& scene) const {
  if (!resolution.empty()) {
    const app::Size2 size = *app::parseSize(resolution, 1, 16384);  // checked by the parser
    scene.render.width = size.width;
    scene.render.height = size.height;
  }
  const int64_t target = spp ? *spp : (seconds ? (int64_t{1} << 20) : scene.render.spp);
  scene.render.spp = target;
  return target;
}

void addRenderQualityOptions(CLI::App& cmd, RenderQualityOptions& o) {
  cmd.add_option("--spp", o.spp, "Samples per pixel (default: the preset's render.spp)")
      ->transform(countIn(1, double(int64_t(1) << 20)));
  cmd.add_option("--time", o.seconds, "Stop after this many seconds (with --spp: whichever comes first)")
      ->check(numberIn(0.0, 1e9, true));
  cmd.add_option("--resolution", o.resolution, "Film size WxH (default: the preset's)")
      ->check(app::sizeValidator(1, 16384));
}

}  // namespace glow::cli
