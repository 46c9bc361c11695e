// Open, save, add, quit: the document-level actions, with the unsaved-changes prompt.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <filesystem>

#include "core/utf8.h"
#include "io/file_access.h"
#include "io/preset.h"
#include "panels/panels.h"

namespace glow::ui {

void commitWorkingScene(EditorContext& ctx, const Scene& working, bool changed) {
  if (changed) ctx.document.beginEdit() = working;
  // A drag or a text field is one undo step: it ends when no widget is active any more.
  if (ctx.document.editing() && !ImGui::IsAnyItemActive()) ctx.document.commitEdit();
}

namespace {

void openNow(EditorContext& ctx, const std::string& path) {
  ctx.autosave();  // the scene being replaced, in case what follows goes wrong
  try {
    // Loading validates the whole preset and reads every mesh before anything is replaced, so a
    // bad file leaves the open scene exactly as it was.
    LoadedScene loaded = loadScene(path);
    ctx.document.reset(std::move(loaded.scene), path);
    ctx.selection = {};
    ctx.recent.add("presets", path);
    ctx.recent.save();
  } catch (const std::exception& e) {
    ctx.reportError(std::string("Could not open the preset:\n") + e.what());
  }
}

}  // namespace

void openPreset(EditorContext& ctx, const std::string& path, bool askIfDirty) {
  if (askIfDirty && ctx.document.dirty() && !ctx.scriptMode) {
    ctx.pending = {PendingAction::Kind::Open, path};
    return;
  }
  openNow(ctx, path);
}

bool savePreset(EditorContext& ctx, const std::string& path) {
  try {
    Scene saved = glow::savePreset(ctx.document.scene(), path);
    ctx.document.markSaved(std::move(saved), path);
    ctx.autosave();  // clean now: this session's recovery file goes
    ctx.recent.add("presets", path);
    ctx.recent.save();
    return true;
  } catch (const std::exception& e) {
    ctx.reportError(std::string("Could not save the preset:\n") + e.what());
    return false;
  }
}

void addMeshFile(EditorContext& ctx, const std::string& path) {
  ctx.autosave();
  try {
    // A preset stores paths as UTF-8 text: refused now rather than at the next save.
    if (!isValidUtf8(path))
      throw GlowError(displayPath(path) + ": the file name is not valid UTF-8, so a preset cannot store it; rename the file");
    Scene scene = ctx.document.scene();
    SceneMesh mesh;
    mesh.name = std::filesystem::path(path).stem().string();
    mesh.source = MeshFile{absolutePath(path)};
    mesh.strands.count = 200;
    scene.meshes.push_back(mesh);
    // The live session reads the file; if it cannot, its error comes back and the edit is undone.
    ctx.document.apply(scene);
    ctx.selection = {Selection::Kind::Mesh, scene.meshes.size() - 1};
    ctx.recent.add("meshes", path);
    ctx.recent.save();
  } catch (const std::exception& e) {
    ctx.reportError(std::string("Could not add the mesh:\n") + e.what());
  }
}

void restoreRecovery(EditorContext& ctx) {
  if (ctx.recoveryOffer.empty()) throw GlowError("no recovery file is offered");
  const RecoveredScene r = ctx.recoveryOffer.front();
  try {
    ctx.document.resetUnsaved(parseRecoveredScene(r), r.documentPath);
  } catch (const std::exception& e) {
    // Kept on disk for a later look; only no longer offered.
    ctx.recoveryOffer.erase(ctx.recoveryOffer.begin());
    ctx.reportError(std::string("Could not restore the recovery file:\n") + e.what());
    return;
  }
  ctx.selection = {};
  ctx.lastMessage = "restored the unsaved changes of " +
                    (r.documentPath.empty() ? std::string("an untitled scene") : displayPath(r.documentPath));
  discardRecovery(ctx);
  ctx.autosave();  // the restored changes are this session's now
}

void discardRecovery(EditorContext& ctx) {
  if (ctx.recoveryOffer.empty()) return;
  if (ctx.recovery) ctx.recovery->discard(ctx.recoveryOffer.front());
  ctx.recoveryOffer.erase(ctx.recoveryOffer.begin());
}

void requestQuit(EditorContext& ctx) {
  if (ctx.document.dirty() && !ctx.scriptMode) ctx.pending = {PendingAction::Kind::Quit, ""};
  else ctx.quitRequested = true;
}

void handleShortcuts(EditorContext& ctx) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false)) {
    if (io.KeyShift) ctx.document.redo();
    else ctx.document.undo();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y, false)) ctx.document.redo();
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false)) {
    if (io.KeyShift || ctx.document.path().empty()) ctx.fileDialog = {FileDialog::Purpose::SavePresetAs, "scene.json", "", true};
    else savePreset(ctx, ctx.document.path());
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_O, false)) ctx.fileDialog = {FileDialog::Purpose::OpenPreset, "", "", true};
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false)) requestQuit(ctx);
}

}  // namespace glow::ui
