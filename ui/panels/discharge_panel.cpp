#include "panels/discharge_panel.h"

#include <imgui.h>

#include "discharge/gas.h"
#include "io/discharge_preset.h"
#include "panels/field_widgets.h"
#include "panels/panels.h"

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

bool editDischarge(EditorContext& ctx, DischargeSettings& s, const std::string& pointer) {
  FieldEditor editor;
  editor.pointer = pointer;
  editor.wedge = [&ctx](const WedgeAxisField& axis) { wedgeThis(ctx, axis); };
  bool changed = gasCombo(s.gas);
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

}  // namespace

bool drawDischargeSection(EditorContext& ctx, Scene& working) {
  if (!ImGui::CollapsingHeader("Discharge", ImGuiTreeNodeFlags_DefaultOpen)) return false;
  ImGui::PushID("scene discharge");
  const bool changed = editDischarge(ctx, working.discharge, "/discharge");
  ImGui::PopID();
  return changed;
}

bool drawDischargeOverride(EditorContext& ctx, const Scene& working, nlohmann::json& override, const std::string& pointer) {
  if (!ImGui::CollapsingHeader("Discharge override")) return false;
  bool overriding = !override.empty();
  bool changed = false;
  if (ImGui::Checkbox("Override the scene's discharge", &overriding)) {
    changed = true;
    if (!overriding) override = nlohmann::json::object();
    else override = nlohmann::json{{"gas", working.discharge.gas}};
  }
  if (!overriding) return changed;
  // Edit the resolved settings; store back only the keys that differ from the scene's.
  DischargeSettings resolved;
  try {
    ObjectReader reader(override, "override", JsonSource{"editor"});
    resolved = readDischarge(reader, working.discharge);
  } catch (const GlowError& e) {
    ctx.reportError(e.what());
    override = nlohmann::json::object();
    return true;
  }
  ImGui::PushID("override");
  if (editDischarge(ctx, resolved, pointer)) {
    changed = true;
    const Json mine = writeDischarge(resolved), scene = writeDischarge(working.discharge);
    nlohmann::json diff = nlohmann::json::object();
    for (auto it = mine.begin(); it != mine.end(); ++it)
      if (scene.at(it.key()) != it.value() || it.key() == "gas") diff[it.key()] = it.value();
    override = diff;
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
  size_t substepped = 0, saturated = 0, unstable = 0, clamped = 0;
  double maxRate = 0.0;
  for (size_t i = 0; i < glow.strandCount(); ++i) {
    const StrandDiagnostics& d = glow.strand(i).diagnostics;
    substepped += d.substeps > d.steps;
    saturated += d.saturated;
    unstable += d.unstable;
    clamped += d.clamped;
    maxRate = std::max(maxRate, d.maxStepRate);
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
  if (status.accuracy.valid)
    ImGui::Text("estimated error %.2e (vs converged solve, %.2f ms)", status.accuracy.relativeError, status.accuracy.referenceMs);
  else
    ImGui::TextDisabled("estimating error against a converged solve...");
  ImGui::Text("strands %.2f ms, render build %.2f ms", status.timings.strandsMs, status.timings.renderMs);
}

}  // namespace glow::ui
