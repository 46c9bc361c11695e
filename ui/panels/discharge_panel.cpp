#include "panels/discharge_panel.h"

#include <imgui.h>

#include <algorithm>

#include "discharge/discharge_override.h"
#include "discharge/gas.h"
#include "discharge/solve_summary.h"
#include "panels/field_widgets.h"
#include "panels/panels.h"
#include "panels/trade_plot.h"

namespace glow::ui {

namespace {

// The gas as a combo over the library, so only known gases can be picked.
bool gasCombo(std::string& gas) {
  bool changed = false;
  if (ImGui::BeginCombo("Gas", gas.c_str())) {
    for (const Gas& g : GasLibrary::builtin().gases())
      if (ImGui::Selectable(g.name.c_str(), g.name == gas)) {
        changed |= g.name != gas;
        gas = g.name;
      }
    ImGui::EndCombo();
  }
  return changed;
}

// discharge.colour: the gas's, or one of the artist's (linear sRGB; its brightness is the physics').
bool colourOverride(DischargeSettings& s) {
  bool own = s.colour.has_value(), changed = false;
  if (ImGui::Checkbox("Own colour", &own)) {
    s.colour = own ? std::optional<Vec3>(GasLibrary::builtin().find(s.gas).colour) : std::nullopt;
    changed = true;
  }
  fieldTooltip("colour: the glow's colour instead of the gas's lines (linear sRGB, used with its largest component 1, "
               "so the brightness stays the physics'); off: the gas's colour");
  if (!s.colour) return changed;
  ImGui::SameLine();
  float rgb[3] = {static_cast<float>(s.colour->x), static_cast<float>(s.colour->y), static_cast<float>(s.colour->z)};
  if (ImGui::ColorEdit3("##colour", rgb, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_NoInputs)) {
    const Vec3 c(rgb[0], rgb[1], rgb[2]);
    if (std::max({c.x, c.y, c.z}) > 0.0) {  // black has no hue: the physics' brightness needs one
      s.colour = c;
      changed = true;
    }
  }
  return changed;
}

bool editDischarge(EditorContext& ctx, DischargeSettings& s, const std::string& pointer) {
  FieldEditor editor;
  editor.pointer = pointer;
  editor.wedge = [&ctx](const WedgeAxisField& axis) { wedgeThis(ctx, axis); };
  editor.unusedBecause = [&s](std::string_view key) { return unusedBecause(s, key); };
  // An integrator's item says what the trade measured or estimated for it, before it is chosen.
  editor.choiceNote = [&ctx, &s](std::string_view key, const char* choice) -> std::string {
    const auto trade = ctx.tradeJob.latest();
    if (key != "solver/integrator" || !trade) return "";
    // The point of that integrator at the current steps and policy, if the trade has one.
    const TradePoint* p = nullptr;
    for (const TradePoint& q : trade->trade.points)
      if (toString(q.solver.integrator) == choice && q.solver.steps == s.solver.steps &&
          q.solver.policy == s.solver.policy && q.solver.accuracy == 0.0)
        p = &q;
    if (!p) return "";
    return describeTradePoint(trade->trade, *p) + (p->solveMs > kLongSolveMs ? "\nThis solve will take long." : "");
  };
  bool changed = gasCombo(s.gas);
  changed |= colourOverride(s);
  WedgeAxisField gases;  // "Wedge this" on the gas: every gas of the library
  for (const Gas& g : GasLibrary::builtin().gases()) gases.list += (gases.list.empty() ? "" : ",") + g.name;
  editor.offerWedge("gas", gases);
  // Every other key through the one field list (the gas combo above replaces its text field).
  std::string gas = s.gas;
  ImGui::PushID("fields");
  s.visitFields([&](const char* key, auto& field, auto&&... rest) {
    if (std::string_view(key) == "gas") return;
    editor(key, field, rest...);
  });
  ImGui::PopID();
  s.gas = gas;
  return changed || editor.changed;
}

// The trade plot under the solver controls; a click chooses (an undoable edit), asking first when
// the solve will take long.
void drawSolveTrade(EditorContext& ctx) {
  if (ctx.tradePlotOpenRequest) ImGui::SetNextItemOpen(*ctx.tradePlotOpenRequest);
  ctx.tradePlotOpenRequest.reset();
  // Closed, nothing is measured: the trade costs a core for a few seconds after a physics edit.
  if (!ImGui::TreeNodeEx("Speed and accuracy")) return;
  const auto stages = ctx.session->latestStages();
  ctx.tradeJob.request(stages);
  const auto measured = ctx.tradeJob.latest();
  if (!measured) {
    ImGui::TextDisabled("measuring the trade on a sample of the strands...");
  } else {
    const bool stale = !stages || measured->glowVersion != stages->versions.glow;
    const float width = std::max(240.0f, ImGui::GetContentRegionAvail().x);
    if (const TradePoint* p = drawTradePlot(measured->trade, stale, ImVec2(width, 0.7f * width)))
      if (!chooseTradePoint(ctx, measured->trade, *p)) ImGui::OpenPopup("Long solve");
    if (stale) ImGui::TextDisabled(ctx.tradeJob.measuring() ? "stale: re-measuring..." : "stale");
    else
      ImGui::TextDisabled("%zu of %zu strands; vs rk45 at 1e-10", measured->trade.sampled, measured->trade.strands);
    fieldTooltip("Filled: default policy; ring: raw; hollow on the top edge: estimated from the step bound and not run "
                 "(too long); the line joins the Pareto front; the large ring is the current choice. Click a point to choose it.");
  }
  if (ImGui::BeginPopupModal("Long solve", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("This solve will take long:");
    ImGui::TextUnformatted(ctx.longSolveText.c_str());
    if (ImGui::Button("Solve with it")) {
      confirmLongSolve(ctx);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      ctx.longSolveChoice.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  ImGui::TreePop();
}

}  // namespace

// What choosing a trade point sets: its integrator, steps and policy, and its accuracy target.
Scene withSolve(Scene scene, const SolverSettings& chosen) {
  SolverSettings& s = scene.discharge.solver;
  s.integrator = chosen.integrator;
  s.steps = chosen.steps;
  s.policy = chosen.policy;
  s.accuracy = chosen.accuracy;
  return scene;
}

bool chooseTradePoint(EditorContext& ctx, const SolveTrade& trade, const TradePoint& point) {
  if (point.solveMs > kLongSolveMs) {
    ctx.longSolveChoice = point.solver;
    ctx.longSolveText = describeTradePoint(trade, point);
    return false;
  }
  ctx.document.apply(withSolve(ctx.document.scene(), point.solver));
  return true;
}

void confirmLongSolve(EditorContext& ctx) {
  if (!ctx.longSolveChoice) return;
  ctx.document.apply(withSolve(ctx.document.scene(), *ctx.longSolveChoice));
  ctx.longSolveChoice.reset();
}

bool drawDischargeSection(EditorContext& ctx, Scene& working) {
  if (!ImGui::CollapsingHeader("Discharge", ImGuiTreeNodeFlags_DefaultOpen)) return false;
  ImGui::PushID("scene discharge");
  bool changed = editDischarge(ctx, working.discharge, "/discharge");
  drawSolveTrade(ctx);  // its choices are edits of the document itself (chooseTradePoint)
  ImGui::PopID();
  return changed;
}

bool drawDischargeOverride(EditorContext& ctx, const Scene& working, DischargeOverride& override, const std::string& pointer) {
  if (!ImGui::CollapsingHeader("Discharge override")) return false;
  bool overriding = !override.empty();
  bool changed = false;
  if (ImGui::Checkbox("Override the scene's discharge", &overriding)) {
    changed = true;
    override = {};
    if (overriding) override.gas = working.discharge.gas;  // an override always names its gas
  }
  if (!overriding) return changed;
  // Edit the resolved settings; keep only the keys that differ from the scene's (and the gas).
  DischargeSettings resolved = applyOverride(working.discharge, override);
  ImGui::PushID("override");
  if (editDischarge(ctx, resolved, pointer)) {
    changed = true;
    override = overrideBetween(resolved, working.discharge);
    override.gas = resolved.gas;
  }
  ImGui::PopID();
  return changed;
}

void drawDiagnostics(EditorContext& ctx) {
  if (!ImGui::CollapsingHeader("Solver report", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const auto stages = ctx.session->latestStages();
  const LiveStatus status = ctx.session->status();
  if (!stages || !stages->glow) {
    ImGui::TextDisabled("solving...");
    return;
  }
  const GlowField& glow = *stages->glow;
  size_t substepped = 0, saturated = 0, unstable = 0, clamped = 0, inaccurate = 0, outOfSteps = 0;
  double maxRate = 0.0, maxEstimate = 0.0;
  SolveSummary chosen;  // only its choice counts: the reasons of an accuracy target's solves
  for (size_t i = 0; i < glow.strandCount(); ++i) {
    const StrandDiagnostics& d = glow.strand(i).diagnostics;
    if (!glow.strand(i).degenerate()) {
      ++chosen.strands;
      ++chosen.choices[static_cast<size_t>(d.choice)];
    }
    substepped += d.substeps > d.steps;
    saturated += d.saturated;
    unstable += d.unstable;
    clamped += d.clamped;
    inaccurate += d.inaccurate;
    outOfSteps += d.stepLimit;
    maxRate = std::max(maxRate, d.maxStepRate);
    maxEstimate = std::max(maxEstimate, d.errorEstimate);
  }
  // A solve still running: how long it will take, from the trade's estimate of that choice.
  if (status.applied < status.submitted) {
    const auto trade = ctx.tradeJob.latest();
    const TradePoint* p = trade ? findTradePoint(trade->trade, ctx.document.scene().discharge.solver) : nullptr;
    if (p && p->solveMs > kLongSolveMs)
      ImGui::TextColored(ImVec4(0.9f, 0.8f, 0.3f, 1), "solving: about %.1f s (the trade's estimate)", p->solveMs / 1000.0);
  }
  ImGui::Text("%zu strands solved in %.2f ms", glow.strandCount(), status.timings.glowMs);
  ImGui::Text("max h|k| %.3g", maxRate);
  auto line = [](const char* what, size_t n, ImVec4 colour) {
    if (n) ImGui::TextColored(colour, "%zu %s", n, what);
    else ImGui::TextDisabled("0 %s", what);
  };
  line("sub-stepped", substepped, ImVec4(0.9f, 0.8f, 0.3f, 1));
  line("saturated (K_max)", saturated, ImVec4(0.9f, 0.6f, 0.3f, 1));
  line("unstable (raw)", unstable, ImVec4(1.0f, 0.35f, 0.3f, 1));
  line("clamped", clamped, ImVec4(1.0f, 0.35f, 0.3f, 1));
  line("inaccurate (estimate above the target, or 1%)", inaccurate, ImVec4(1.0f, 0.35f, 0.3f, 1));
  line("out of steps (rest exponential)", outOfSteps, ImVec4(1.0f, 0.35f, 0.3f, 1));
  ImGui::Text("largest error bound %.2e (the solver's own estimate)", maxEstimate);
  // With solver.accuracy set the solver chose each strand's solve (discharge/accurate_solve.h).
  if (chosen.choices[static_cast<size_t>(SolverChoice::Given)] < chosen.strands) {
    ImGui::TextWrapped("chosen for the accuracy target: %s", describeChoices(chosen).c_str());
    fieldTooltip("Each strand's integrator and table steps, chosen as the cheapest that meet solver.accuracy; "
                 "glow solve's CSV has the choice, the terms each strand has and the evaluations it cost");
  }
  if (status.accuracy.valid && status.accuracy.glowVersion == stages->versions.glow)
    ImGui::Text("estimated error %.2e (vs converged solve, %.2f ms)", status.accuracy.relativeError, status.accuracy.referenceMs);
  else if (status.accuracy.valid)  // of an earlier solve: greyed until re-measured
    ImGui::TextDisabled("estimated error %.2e (stale: of the previous solve; re-measuring)", status.accuracy.relativeError);
  else
    ImGui::TextDisabled("estimating error against a converged solve...");
  const StageTimings& t = status.timings;
  ImGui::Text("strands %.2f ms, glow light %.2f ms, BVH %.2f ms", t.strandsMs, t.glowLightMs, t.surfacesMs);
  fieldTooltip("The latest run of each stage; an edit re-runs only the stages that read what it changed");
}

}  // namespace glow::ui
