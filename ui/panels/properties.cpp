// The properties pane (Houdini's parameter pane): the selected object's source, transform,
// material, strands and discharge override, then the scene-wide sections.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <functional>

#include "panels/discharge_panel.h"
#include "panels/field_widgets.h"
#include "panels/panels.h"
#include "render/colour_config.h"

namespace glow::ui {

namespace {

// A combo over the alternatives of a variant; switching kind starts from that kind's defaults.
template <class Variant, size_t... I>
bool variantCombo(const char* label, Variant& value, std::index_sequence<I...>) {
  const char* current = std::visit([](const auto& k) { return std::decay_t<decltype(k)>::kName; }, value);
  bool changed = false;
  if (ImGui::BeginCombo(label, current)) {
    auto item = [&](auto kind) {
      if (ImGui::Selectable(decltype(kind)::kName, std::string(current) == decltype(kind)::kName) &&
          std::string(current) != decltype(kind)::kName) {
        value = kind;
        changed = true;
      }
    };
    (item(std::variant_alternative_t<I, Variant>{}), ...);
    ImGui::EndCombo();
  }
  return changed;
}

using WedgeSink = std::function<void(const WedgeAxisField&)>;

template <class Variant>
bool editVariant(const char* label, Variant& value, const std::string& pointer, const WedgeSink& wedge) {
  bool changed = variantCombo(label, value, std::make_index_sequence<std::variant_size_v<Variant>>{});
  changed |= std::visit([&](auto& kind) { return editFields(kind, pointer, wedge); }, value);
  return changed;
}

bool editMeshSource(SceneMesh& mesh, const std::string& pointer, const WedgeSink& wedge) {
  bool changed = false;
  bool isFile = std::holds_alternative<MeshFile>(mesh.source);
  if (ImGui::RadioButton("Procedural", !isFile) && isFile) {
    mesh.source = ProceduralMesh{CubeMesh{}};
    changed = true;
  }
  ImGui::SameLine();
  if (ImGui::RadioButton("File", isFile) && !isFile) {
    mesh.source = MeshFile{""};
    changed = true;
  }
  if (auto* file = std::get_if<MeshFile>(&mesh.source)) {
    changed |= ImGui::InputText("Path", &file->path, ImGuiInputTextFlags_EnterReturnsTrue);
    fieldTooltip("OBJ, OFF, PLY, STL or OM; relative to the preset. Press Enter to load.");
  } else {
    changed |= editVariant("Kind", std::get<ProceduralMesh>(mesh.source), pointer + "/source", wedge);
  }
  return changed;
}

// `pointer` is the mesh's place in the preset ("/meshes/2").
bool editMesh(SceneMesh& mesh, const std::string& pointer, const WedgeSink& wedge) {
  bool changed = false;
  changed |= ImGui::InputText("Name", &mesh.name);
  if (ImGui::CollapsingHeader("Source", ImGuiTreeNodeFlags_DefaultOpen)) changed |= editMeshSource(mesh, pointer, wedge);
  if (ImGui::CollapsingHeader("Transform", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= editFields(mesh.transform, pointer + "/transform", wedge);
    // Non-zero scale: the preset reader rejects 0.
    for (int i = 0; i < 3; ++i)
      if (mesh.transform.scale[i] == 0.0) mesh.transform.scale[i] = 1e-3;
  }
  if (ImGui::CollapsingHeader("Material", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= editVariant("Type", mesh.material, pointer + "/material", wedge);
    if (auto* c = std::get_if<ConductorMaterial>(&mesh.material)) {
      const auto& names = metalNames();
      if (std::find(names.begin(), names.end(), c->metal) == names.end()) c->metal = names.front();
    }
  }
  if (ImGui::CollapsingHeader("Strands", ImGuiTreeNodeFlags_DefaultOpen))
    changed |= editFields(mesh.strands, pointer + "/strands", wedge);
  return changed;
}

bool editStrand(ExplicitStrand& strand) {
  bool changed = false;
  if (ImGui::CollapsingHeader("Control points", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (int i = 0; i < 4; ++i) {
      double lo = -1e6, hi = 1e6;
      changed |= ImGui::DragScalarN(("P" + std::to_string(i)).c_str(), ImGuiDataType_Double, &strand.curve.p[i].x, 3, 0.01f,
                                    &lo, &hi, "%.3f");
    }
    fieldTooltip("Cubic Bezier in world space; electrons start at P0 (the cathode)");
  }
  return changed;
}

}  // namespace

// The OCIO config's displays and views (render/colour_config.h): any studio config's when $OCIO
// is set, else the built-in sRGB display's.
static void drawViewChooser(EditorContext& ctx) {
  const auto config = ColourConfig::active();
  const std::string display = ctx.display.display.empty() ? config->defaultDisplay() : ctx.display.display;
  const std::vector<std::string> displays = config->displays();
  if (displays.size() > 1 && ImGui::BeginCombo("Display device", display.c_str())) {
    for (const std::string& d : displays)
      if (ImGui::Selectable(d.c_str(), d == display)) {
        ctx.display.display = d;
        ctx.display.view.clear();
      }
    ImGui::EndCombo();
  }
  const std::string view = ctx.display.view.empty() ? config->defaultView(display) : ctx.display.view;
  if (ImGui::BeginCombo("View", view.c_str())) {
    for (const std::string& v : config->views(display))
      if (ImGui::Selectable(v.c_str(), v == view)) ctx.display.view = v;
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("OpenColorIO config: %s", config->origin().c_str());
}

void drawProperties(EditorContext& ctx, const WindowLayout& layout) {
  ImGui::SetNextWindowPos(ImVec2(layout.width - layout.rightWidth, layout.menuHeight));
  ImGui::SetNextWindowSize(ImVec2(layout.rightWidth, layout.height - layout.menuHeight - layout.statusHeight));
  ImGui::Begin("Properties", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PushItemWidth(-140);
  Scene working = ctx.document.scene();
  bool changed = false;
  const Selection sel = ctx.selection;
  const WedgeSink wedge = [&ctx](const WedgeAxisField& axis) { wedgeThis(ctx, axis); };
  if (sel.kind == Selection::Kind::Mesh && sel.index < working.meshes.size()) {
    ImGui::PushID("mesh");
    SceneMesh& mesh = working.meshes[sel.index];
    const std::string pointer = "/meshes/" + std::to_string(sel.index);
    changed |= editMesh(mesh, pointer, wedge);
    changed |= drawDischargeOverride(ctx, working, mesh.discharge_override, pointer + "/discharge");
    ImGui::PopID();
  } else if (sel.kind == Selection::Kind::Strand && sel.index < working.strands.size()) {
    ImGui::PushID("strand");
    changed |= editStrand(working.strands[sel.index]);
    changed |= drawDischargeOverride(ctx, working, working.strands[sel.index].discharge_override,
                                     "/strands/" + std::to_string(sel.index) + "/discharge");
    ImGui::PopID();
  } else {
    ImGui::TextDisabled("Select a mesh or strand in the Scene list.");
  }
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextDisabled("Scene");
  changed |= drawDischargeSection(ctx, working);
  if (ImGui::CollapsingHeader("Camera")) changed |= editFields(working.camera, "/camera", wedge);
  if (ImGui::CollapsingHeader("Environment")) changed |= editFields(working.environment, "/environment", wedge);
  if (ImGui::CollapsingHeader("Render")) changed |= editFields(working.render, "/render", wedge);
  if (ImGui::CollapsingHeader("Viewport", ImGuiTreeNodeFlags_DefaultOpen)) {
    int buffer = static_cast<int>(ctx.display.buffer);
    if (ImGui::Combo("Display", &buffer, kDisplayNames, 6)) ctx.display.buffer = DisplayBuffer(buffer);
    drawViewChooser(ctx);
    const double lo = -20.0, hi = 20.0;
    changed |= ImGui::SliderScalar("Exposure (ev)", ImGuiDataType_Double, &working.camera.exposure_ev, &lo, &hi, "%.2f");
    ImGui::Checkbox("Strand overlay", &ctx.display.showStrands);
    ImGui::SameLine();
    ImGui::Checkbox("Roots", &ctx.display.showRoots);
  }
  drawDiagnostics(ctx);
  ImGui::PopItemWidth();
  ImGui::End();
  commitWorkingScene(ctx, working, changed);
}

}  // namespace glow::ui
