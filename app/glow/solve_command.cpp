// glow solve PRESET: solves every strand's discharge (MODEL.md sections 2-3) and writes the state
// at every table node, with each strand's diagnostics, as CSV. Thin: parse, build the glow
// field the renderer would see, write.
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.h"
#include "common_options.h"
#include "core/interrupt.h"
#include "number_options.h"
#include "discharge/accurate_solve.h"
#include "discharge/glow_field.h"
#include "discharge/solve_profile.h"
#include "discharge/solve_summary.h"
#include "io/atomic_file.h"
#include "io/preset.h"
#include "pipeline/scene_glow.h"
#include "strands/strand_set.h"

namespace glow::cli {

namespace {

struct SolveOptions {
  std::string preset, out;
  std::optional<std::string> integrator, mode, policy;
  std::optional<int64_t> steps;
  std::optional<double> tolerance, accuracy;
  PresetEditOptions edits;
};

// The command line's choices replace the preset's on every strand (scene, mesh and strand
// overrides alike), so one run compares one solver configuration.
void applyOverrides(const SolveOptions& o, SolverSettings& s) {
  if (o.integrator) s.integrator = *parseIntegrator(*o.integrator);
  if (o.mode) s.mode = *parseEvaluationMode(*o.mode);
  if (o.policy) s.policy = *parseStabilityPolicy(*o.policy);
  if (o.steps) s.steps = *o.steps;
  if (o.tolerance) s.tolerance = *o.tolerance;
  if (o.accuracy) s.accuracy = *o.accuracy;
}

constexpr const char* kHeader =
    "strand,mesh,node,s,gamma,w,alpha,power,cumulative_power,active_radius,"
    "integrator,mode,policy,steps,substeps,rejected_steps,clamped_steps,max_step_rate,max_taken_rate,"
    "clamped,saturated,unstable,step_limit,estimated_error,inaccurate,negligible_from,"
    "accuracy,choice,terms,interpolation_error,evaluations";

// One row per strand and node (discharge/solve_profile.h), with the strand's solver diagnostics.
void writeProfile(std::ostream& out, const GlowField& field, const StrandSet& set) {
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << kHeader << "\n";
  for (const SolveProfileRow& row : solveProfile(field)) {
    throwIfInterrupted();
    const GlowStrand& g = field.strand(row.strand);
    const SolverSettings& solver = g.solver.settings();
    const StrandDiagnostics& d = g.diagnostics;
    const StrandSample& p = row.state;
    out << row.strand << "," << set.strands[row.strand].mesh << "," << row.node << "," << row.s << "," << p.gamma << ","
        << std::sqrt(p.widthSq) << "," << p.alpha << "," << p.powerDensity << "," << p.power << "," << p.activeRadius
        << "," << toString(solver.integrator) << "," << toString(solver.mode) << "," << toString(solver.policy) << ","
        << d.steps << "," << d.substeps << "," << d.rejectedSteps << "," << d.clampedSteps << "," << d.maxStepRate
        << "," << d.maxTakenRate << "," << d.clamped << "," << d.saturated << "," << d.unstable << "," << d.stepLimit
        << "," << d.errorEstimate << "," << d.inaccurate << ",";
    if (d.negligibleFrom >= 0.0) out << d.negligibleFrom;
    out << "," << solver.accuracy << "," << describeChoice(d.choice) << "," << describeTerms(strandTerms(g.solver.coefficients()))
        << "," << d.interpolationError << "," << d.evaluations
        << "\n";
  }
}

void run(const SolveOptions& o, Report& report) {
  checkOutputWritable(o.out, {".csv"});  // before solving (io/atomic_file.h)
  const LoadedScene loaded = loadScene(o.preset, o.edits.edits());
  const StrandSet set = forScene(o.preset, [&] { return generateSceneStrands(loaded.scene, loaded.geometry); });
  const GlowField field = forScene(o.preset, [&] {
    std::vector<GlowStrandInput> inputs = glowStrandInputs(set, resolveDischarge(loaded.scene));
    for (GlowStrandInput& input : inputs) applyOverrides(o, input.settings.solver);
    return GlowField(inputs);
  });
  throwIfInterrupted();

  writeFileAtomically(o.out, [&](std::ostream& out) { writeProfile(out, field, set); });
  report.wrote(o.out, "csv");

  const SolveSummary summary = summarizeSolve(field);
  for (const auto& msg : set.messages) report.note(msg);
  if (summary.skipped > 0) report.note(std::to_string(summary.skipped) + " zero-length strands skipped");
  std::ostringstream line;
  line << "solved " << summary.strands << " strands, " << summary.all.substeps << " steps taken; total power "
       << summary.totalPower << "; max h|k| " << summary.all.maxStepRate << "; flags: " << describeFlags(summary.all)
       << " (" << summary.flaggedStrands << " strands clamped, unstable, out of budget or inaccurate)";
  if (summary.choices[static_cast<size_t>(SolverChoice::Given)] < summary.strands)
    line << "\nchosen for the accuracy target: " << describeChoices(summary);
  line << "\nwrote " << o.out;
  report.summaryLine(line.str());
  Json& json = report.summary();
  json["strands"] = summary.strands;
  json["skipped_strands"] = summary.skipped;
  json["flagged_strands"] = summary.flaggedStrands;
  json["total_power"] = summary.totalPower;
  json["solver"] = solverFlagsJson(summary.all);
  json["choices"] = describeChoices(summary);
}

}  // namespace

void addSolveCommand(CLI::App& app) {
  auto o = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "solve",
      "Solve the discharge along every strand of a preset (MODEL.md sections 2-3) and write, per strand and "
      "table node: s, Gamma, w, alpha, emitted power per unit length and cumulative, the active-region radius, "
      "and the strand's solver diagnostics (steps taken, max h|k|, clamped / saturated / unstable / step-limit "
      "flags) as CSV. Options replace the preset's solver settings on every strand.");
  cmd->add_option("preset", o->preset, "Preset (.json)")->required();
  cmd->add_option("--integrator", o->integrator,
                  "euler (order 1), midpoint (2), rk4 (4), rk45 (adaptive Dormand-Prince 5(4)), exponential "
                  "(exact for constant k, unconditionally stable)")
      ->check(CLI::IsMember({"euler", "midpoint", "rk4", "rk45", "exponential"}));
  cmd->add_option("--steps", o->steps, "Table intervals per strand")->transform(countIn(1, 1e6));
  cmd->add_option("--tolerance", o->tolerance, "Relative error per step of rk45")->check(numberIn(1e-12, 1e-1));
  cmd->add_option("--accuracy", o->accuracy,
                  "Relative error target of each strand's emitted power: the solver chooses the integrator and the "
                  "table's resolution (--integrator, --steps, --policy, --tolerance are then unused) and says why in the "
                  "choice column; 0: as set")
      ->check(numberIn(0.0, 1e-1));
  cmd->add_option("--mode", o->mode,
                  "cached: solve once into a table and interpolate; pointwise: integrate from the root at every "
                  "lookup (the paper's; every CSV row is such a lookup)")
      ->check(CLI::IsMember({"cached", "pointwise"}));
  cmd->add_option("--policy", o->policy,
                  "default: sub-step explicit integrators back inside their stability and accuracy bounds; raw: "
                  "exactly the asked steps, results clamped to finite non-negative values and flagged")
      ->check(CLI::IsMember({"default", "raw"}));
  cmd->add_option("-o,--out", o->out, "Output CSV (written atomically)")->required();
  addPresetEditOption(*cmd, o->edits);
  auto common = addCommonOptions(*cmd);
  cmd->callback([o, common] { runReported("solve", *common, [&](Report& r) { run(*o, r); }); });
}

}  // namespace glow::cli
