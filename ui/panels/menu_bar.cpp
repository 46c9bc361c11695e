// The main menu: File, Edit, Add, View.
#include <imgui.h>

#include "document/look_dev_defaults.h"
#include "panels/panels.h"
#include "render/colour_config.h"

namespace glow::ui {

namespace {

template <class Kind>
void addProceduralItem(EditorContext& ctx) {
  if (!ImGui::MenuItem(Kind::kName)) return;
  const ProceduralMesh source{Kind{}};
  const TriangleMesh geometry = buildProceduralMesh(source);  // milliseconds: a procedural mesh
  addMesh(ctx, newMesh(Kind::kName, source, geometry), geometry);
}

template <size_t... I>
void addProceduralItems(EditorContext& ctx, std::index_sequence<I...>) {
  (addProceduralItem<std::variant_alternative_t<I, ProceduralMesh>>(ctx), ...);
}

}  // namespace

void drawMenuBar(EditorContext& ctx) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) newDocument(ctx);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) ctx.fileDialog = {FileDialog::Purpose::OpenPreset, "", "", true};
    if (ImGui::BeginMenu("Open Recent", !ctx.recent.list("presets").empty())) {
      for (const std::string& p : ctx.recent.list("presets"))
        if (ImGui::MenuItem(p.c_str())) openPreset(ctx, p);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S", false, true)) {
      if (ctx.document.path().empty()) ctx.fileDialog = {FileDialog::Purpose::SavePresetAs, "scene.json", "", true};
      else savePreset(ctx, ctx.document.path());
    }
    if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S"))
      ctx.fileDialog = {FileDialog::Purpose::SavePresetAs, ctx.document.path().empty() ? "scene.json" : ctx.document.path(), "", true};
    ImGui::Separator();
    if (ImGui::MenuItem("Export EXR...", nullptr, false, !ctx.exportJob.running())) ctx.exportDialogOpen = true;
    if (ImGui::MenuItem("Export Viewport PNG...")) ctx.fileDialog = {FileDialog::Purpose::ExportPng, "viewport.png", "", true};
    if (ImGui::MenuItem("Save Viewport Film as EXR...", nullptr, false, !ctx.exportJob.running()))
      ctx.fileDialog = {FileDialog::Purpose::ExportFilm, "viewport.exr", "", true};
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit(ctx);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, ctx.document.canUndo())) ctx.document.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, ctx.document.canRedo())) ctx.document.redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Add")) {
    if (ImGui::BeginMenu("Procedural Mesh")) {
      addProceduralItems(ctx, std::make_index_sequence<std::variant_size_v<ProceduralMesh>>{});
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Mesh File...")) ctx.fileDialog = {FileDialog::Purpose::AddMesh, "", "", true};
    if (ImGui::BeginMenu("Recent Meshes", !ctx.recent.list("meshes").empty())) {
      for (const std::string& p : ctx.recent.list("meshes"))
        if (ImGui::MenuItem(p.c_str())) addMeshFile(ctx, p);
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Neon Tube Strand")) {
      // A straight column in front of the camera's target; edit its points in Properties.
      Scene scene = ctx.document.scene();
      const Vec3 c = scene.camera.target;
      scene.strands.push_back(ExplicitStrand{CubicBezier{{c + Vec3(-1, 0.5, 0), c + Vec3(-0.33, 0.5, 0),
                                                          c + Vec3(0.33, 0.5, 0), c + Vec3(1, 0.5, 0)}}});
      ctx.document.apply(scene);
      ctx.selection = {Selection::Kind::Strand, scene.strands.size() - 1};
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    for (int i = 0; i < 6; ++i)
      if (ImGui::MenuItem(kDisplayNames[i], nullptr, ctx.display.buffer == DisplayBuffer(i))) ctx.display.buffer = DisplayBuffer(i);
    ImGui::Separator();
    ImGui::MenuItem("Strand Overlay", "O", &ctx.display.showStrands);
    ImGui::MenuItem("Root Samples", nullptr, &ctx.display.showRoots);
    ImGui::Separator();
    {  // the OCIO views of the shown display
      const auto config = ColourConfig::active();
      const std::string display = ctx.display.display.empty() ? config->defaultDisplay() : ctx.display.display;
      const std::string view = ctx.display.view.empty() ? config->defaultView(display) : ctx.display.view;
      for (const std::string& v : config->views(display))
        if (ImGui::MenuItem(v.c_str(), nullptr, v == view)) ctx.display.view = v;
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Take Snapshot", "K")) takeSnapshot(ctx);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Window")) {
    ImGui::MenuItem("Wedge", nullptr, &ctx.wedge.open);
    ImGui::MenuItem("Contact Sheet", nullptr, &ctx.wedge.sheetOpen, ctx.wedgeJob.latest() != nullptr);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

}  // namespace glow::ui
