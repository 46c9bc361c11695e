// The outliner: the scene's meshes and hand-drawn strands; select, add, remove.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "panels/panels.h"

namespace glow::ui {

namespace {

const char* kindName(const SceneMesh& m) {
  if (std::holds_alternative<MeshFile>(m.source)) return "file";
  return std::visit([](const auto& k) { return std::decay_t<decltype(k)>::kName; }, std::get<ProceduralMesh>(m.source));
}

}  // namespace

void drawOutliner(EditorContext& ctx, const WindowLayout& layout) {
  ImGui::SetNextWindowPos(ImVec2(0, layout.menuHeight));
  ImGui::SetNextWindowSize(ImVec2(layout.leftWidth, layout.height - layout.menuHeight - layout.statusHeight));
  ImGui::Begin("Scene", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const Scene& scene = ctx.document.scene();
  std::optional<Selection> remove;
  ImGui::TextDisabled("Meshes");
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const bool selected = ctx.selection.kind == Selection::Kind::Mesh && ctx.selection.index == i;
    const std::string label = scene.meshes[i].name + "##mesh" + std::to_string(i);
    if (ImGui::Selectable(label.c_str(), selected)) ctx.selection = {Selection::Kind::Mesh, i};
    if (ImGui::IsItemHovered()) {
      const int64_t count = scene.meshes[i].strands.count;
      ImGui::SetTooltip("%s mesh%s", kindName(scene.meshes[i]),
                        count > 0 ? (", grows " + std::to_string(count) + " strands").c_str() : "");
    }
    if (scene.meshes[i].strands.count > 0) {
      ImGui::SameLine(layout.leftWidth - 28);
      ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.25f, 1.0f), "%s", "~");
    }
  }
  ImGui::Spacing();
  ImGui::TextDisabled("Hand-drawn strands");
  for (size_t i = 0; i < scene.strands.size(); ++i) {
    const bool selected = ctx.selection.kind == Selection::Kind::Strand && ctx.selection.index == i;
    if (ImGui::Selectable(("strand " + std::to_string(i) + "##strand").c_str(), selected)) ctx.selection = {Selection::Kind::Strand, i};
  }
  ImGui::Spacing();
  ImGui::Separator();
  if (ImGui::Button("Add...")) ImGui::OpenPopup("add");
  if (ImGui::BeginPopup("add")) {
    ImGui::TextDisabled("See the Add menu for every kind");
    if (ImGui::MenuItem("Mesh file...")) ctx.fileDialog = {FileDialog::Purpose::AddMesh, "", "", true};
    ImGui::EndPopup();
  }
  ImGui::SameLine();
  const bool canRemove = ctx.selection.kind != Selection::Kind::None;
  if (!canRemove) ImGui::BeginDisabled();
  if (ImGui::Button("Remove") || (canRemove && ImGui::IsWindowFocused() && ImGui::IsKeyPressed(GLFW_KEY_DELETE)))
    remove = ctx.selection;
  if (!canRemove) ImGui::EndDisabled();
  if (remove) {
    Scene edited = scene;
    if (remove->kind == Selection::Kind::Mesh && remove->index < edited.meshes.size())
      edited.meshes.erase(edited.meshes.begin() + static_cast<long>(remove->index));
    if (remove->kind == Selection::Kind::Strand && remove->index < edited.strands.size())
      edited.strands.erase(edited.strands.begin() + static_cast<long>(remove->index));
    ctx.document.apply(edited);
    ctx.selection = {};
  }
  ImGui::End();
}

}  // namespace glow::ui
