// Open, save, add, quit: the document-level actions, with the unsaved-changes prompt.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <filesystem>

#include "document/look_dev_defaults.h"
#include "io/mesh_file.h"
#include "core/resources.h"
#include "core/utf8.h"
#include "io/file_access.h"
#include "io/preset.h"
#include "panels/panels.h"

namespace glow::ui {

void commitWorkingScene(EditorContext& ctx, const Scene& working, bool changed) {
  if (changed) ctx.document.edit(working);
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

void addMesh(EditorContext& ctx, SceneMesh mesh, const TriangleMesh& geometry) {
  const AddedMesh added = withAddedMesh(ctx.document.scene(), std::move(mesh), geometry);
  ctx.document.apply(added.scene);
  ctx.selection = {Selection::Kind::Mesh, added.scene.meshes.size() - 1};
  std::string message;
  if (added.framed) message = "the camera framed the new mesh";
  if (added.lit) message += std::string(added.framed ? "; " : "") + "the studio environment lights the scene";
  if (!message.empty()) ctx.lastMessage = message + " (Undo reverts)";
}

void addMeshFile(EditorContext& ctx, const std::string& path) {
  ctx.autosave();
  // A preset stores paths as UTF-8 text: refused now rather than at the next save.
  if (!isValidUtf8(path)) {
    ctx.reportError("Could not add the mesh:\n" + displayPath(path) +
                    ": the file name is not valid UTF-8, so a preset cannot store it; rename the file");
    return;
  }
  // Read in the background: the window keeps drawing while a large mesh loads.
  const std::string absolute = absolutePath(path);
  ctx.imports.push_back({absolute, std::async(std::launch::async, [absolute] { return loadMeshFile(absolute); })});
  ctx.recent.add("meshes", path);
  ctx.recent.save();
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

void finishMeshImports(EditorContext& ctx) {
  for (auto it = ctx.imports.begin(); it != ctx.imports.end();) {
    if (it->mesh.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      ++it;
      continue;
    }
    try {
      const TriangleMesh geometry = it->mesh.get();
      addMesh(ctx, newMesh(std::filesystem::path(it->path).stem().string(), MeshFile{it->path}, geometry), geometry);
    } catch (const std::exception& e) {
      ctx.reportError(std::string("Could not add the mesh:\n") + e.what());
    }
    it = ctx.imports.erase(it);
  }
}

void newDocument(EditorContext& ctx, bool askIfDirty) {
  if (askIfDirty && ctx.document.dirty() && !ctx.scriptMode) {
    ctx.pending = {PendingAction::Kind::New, ""};
    return;
  }
  try {
    ctx.document.reset(newScene(resourcePath("new_scene.json")), "", /*saved=*/false);
    ctx.selection = {};
  } catch (const std::exception& e) {
    ctx.reportError(std::string("Could not make a new scene:\n") + e.what());
  }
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
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_N, false)) newDocument(ctx);
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false)) requestQuit(ctx);
}

}  // namespace glow::ui
