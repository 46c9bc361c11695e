// Modal dialogs: a small file browser, the unsaved-changes prompt, errors, and the export form.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

#include "io/file_access.h"
#include "io/preset.h"
#include "panels/panels.h"

namespace glow::ui {

namespace fs = std::filesystem;

namespace {

const char* dialogTitle(FileDialog::Purpose p) {
  switch (p) {
    case FileDialog::Purpose::OpenPreset: return "Open preset";
    case FileDialog::Purpose::SavePresetAs: return "Save preset as";
    case FileDialog::Purpose::AddMesh: return "Add mesh file";
    case FileDialog::Purpose::ExportExr: return "Export EXR to";
    case FileDialog::Purpose::ExportPng: return "Export viewport PNG to";
    case FileDialog::Purpose::ExportFilm: return "Save the viewport's film as EXR to";
    default: return "File";
  }
}

std::vector<std::string> extensionsFor(FileDialog::Purpose p) {
  switch (p) {
    case FileDialog::Purpose::OpenPreset:
    case FileDialog::Purpose::SavePresetAs: return {".json"};
    case FileDialog::Purpose::AddMesh: return {".obj", ".off", ".ply", ".stl", ".om"};
    case FileDialog::Purpose::ExportExr:
    case FileDialog::Purpose::ExportFilm: return {".exr"};
    case FileDialog::Purpose::ExportPng: return {".png"};
    default: return {};
  }
}

void finishFileDialog(EditorContext& ctx, const std::string& path);

void drawFileDialog(EditorContext& ctx) {
  FileDialog& d = ctx.fileDialog;
  if (d.purpose == FileDialog::Purpose::None) return;
  const char* title = dialogTitle(d.purpose);
  if (d.justOpened) {
    ImGui::OpenPopup(title);
    std::error_code ec;
    if (d.directory.empty()) d.directory = fs::current_path(ec).string();
    if (d.directory.empty()) d.directory = "/";
    d.justOpened = false;
  }
  ImGui::SetNextWindowSize(ImVec2(640, 420), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr)) return;
  ImGui::TextDisabled("%s", displayPath(d.directory).c_str());
  ImGui::BeginChild("entries", ImVec2(0, -60), true);
  const auto exts = extensionsFor(d.purpose);
  if (ImGui::Selectable("..")) d.directory = fs::path(d.directory).parent_path().string();
  // Listed through io/file_access.h: an entry that cannot be looked at (a link loop, no
  // permission) is left out instead of throwing from inside the frame.
  std::vector<DirectoryEntry> entries = listDirectory(d.directory);
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) {
    return std::make_pair(!a.directory, a.name) < std::make_pair(!b.directory, b.name);
  });
  for (const auto& e : entries) {
    const std::string full = (fs::path(d.directory) / e.name).string();
    const std::string shown = displayPath(e.name);
    if (e.directory) {
      if (ImGui::Selectable((shown + "/").c_str())) d.directory = full;
    } else if (exts.empty() || std::find(exts.begin(), exts.end(), fs::path(e.name).extension().string()) != exts.end()) {
      if (ImGui::Selectable(shown.c_str(), d.path == full, ImGuiSelectableFlags_AllowDoubleClick)) {
        d.path = full;
        if (ImGui::IsMouseDoubleClicked(0)) finishFileDialog(ctx, d.path);
      }
    }
  }
  ImGui::EndChild();
  ImGui::SetNextItemWidth(-160);
  const bool enter = ImGui::InputText("##path", &d.path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("OK", ImVec2(70, 0)) || enter) {
    std::string path = d.path;
    if (!path.empty() && fs::path(path).is_relative()) path = (fs::path(d.directory) / path).string();
    if (!path.empty()) finishFileDialog(ctx, path);
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(70, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    d.purpose = FileDialog::Purpose::None;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void finishFileDialog(EditorContext& ctx, const std::string& path) {
  const FileDialog::Purpose purpose = ctx.fileDialog.purpose;
  ctx.fileDialog.purpose = FileDialog::Purpose::None;
  ImGui::CloseCurrentPopup();
  switch (purpose) {
    case FileDialog::Purpose::OpenPreset: openPreset(ctx, path); break;
    case FileDialog::Purpose::SavePresetAs: savePreset(ctx, path); break;
    case FileDialog::Purpose::AddMesh: addMeshFile(ctx, path); break;
    case FileDialog::Purpose::ExportExr: ctx.exportRequest.path = path; break;
    case FileDialog::Purpose::ExportPng: ctx.pngExportPath = path; break;  // not the EXR dialog's path
    case FileDialog::Purpose::ExportFilm:
      if (!ctx.exportJob.startFilm(ctx.session->latestFrame(), path))
        ctx.reportError("No full-resolution pass to save yet (or an export is running).");
      break;
    default: break;
  }
}

void drawUnsavedPrompt(EditorContext& ctx) {
  if (ctx.pending.kind == PendingAction::Kind::None) return;
  const char* title = "Unsaved changes";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s has unsaved changes.", ctx.document.path().empty() ? "This scene" : ctx.document.path().c_str());
  ImGui::Text("Save them before %s?", ctx.pending.kind == PendingAction::Kind::Quit  ? "quitting"
                                      : ctx.pending.kind == PendingAction::Kind::New ? "starting a new scene"
                                                                                     : "opening another preset");
  auto proceed = [&] {
    const PendingAction action = ctx.pending;
    ctx.pending = {};
    ImGui::CloseCurrentPopup();
    if (action.kind == PendingAction::Kind::Quit) ctx.quitRequested = true;
    if (action.kind == PendingAction::Kind::Open) openPreset(ctx, action.path, /*askIfDirty=*/false);
    if (action.kind == PendingAction::Kind::New) newDocument(ctx, /*askIfDirty=*/false);
  };
  if (ImGui::Button("Save", ImVec2(100, 0))) {
    if (ctx.document.path().empty()) {
      ctx.pending = {};
      ImGui::CloseCurrentPopup();
      ctx.fileDialog = {FileDialog::Purpose::SavePresetAs, "scene.json", "", true};
    } else if (savePreset(ctx, ctx.document.path())) {
      proceed();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard", ImVec2(100, 0))) proceed();
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0))) {
    ctx.pending = {};
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// A session that ended without a clean exit left its recovery file: offer it, newest first.
void drawRecoveryPrompt(EditorContext& ctx) {
  if (ctx.recoveryOffer.empty() || !ctx.errors.empty()) return;
  const char* title = "Recover unsaved changes";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const RecoveredScene& r = ctx.recoveryOffer.front();
  ImGui::Text("Glow did not close cleanly. The unsaved changes to %s were kept (autosaved %s).",
              r.documentPath.empty() ? "an untitled scene" : displayPath(r.documentPath).c_str(), r.savedAt.c_str());
  ImGui::Text("Restore them? The open scene is replaced; nothing on disk changes until you save.");
  if (ImGui::Button("Restore", ImVec2(100, 0))) {
    restoreRecovery(ctx);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard", ImVec2(100, 0))) {
    discardRecovery(ctx);
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void drawErrors(EditorContext& ctx) {
  if (ctx.errors.empty()) return;
  const char* title = "Error";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::PushTextWrapPos(640);
  ImGui::TextUnformatted(ctx.errors.front().c_str());
  ImGui::PopTextWrapPos();
  ImGui::TextDisabled("The scene was left as it was.");
  if (ImGui::Button("OK", ImVec2(100, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter))) {
    ctx.errors.erase(ctx.errors.begin());
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void drawExportDialog(EditorContext& ctx) {
  if (!ctx.exportDialogOpen) return;
  const char* title = "Export EXR";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ExportRequest& r = ctx.exportRequest;
  ImGui::SetNextItemWidth(360);
  ImGui::InputText("File", &r.path);
  int size[2] = {r.width, r.height};
  ImGui::SetNextItemWidth(200);
  if (ImGui::InputInt2("Resolution", size)) {
    r.width = std::clamp(size[0], 1, 16384);
    r.height = std::clamp(size[1], 1, 16384);
  }
  ImGui::SetNextItemWidth(200);
  if (ImGui::InputInt("Samples per pixel", &r.samplesPerPixel)) r.samplesPerPixel = std::clamp(r.samplesPerPixel, 1, 1 << 20);
  ImGui::Checkbox("Denoise (Combined denoised, Noisy Image raw)", &r.denoise);
  ImGui::TextDisabled("All buffers: beauty, albedo, normal, depth, variance, sample count; the preset in the metadata.");
  if (ImGui::Button("Render", ImVec2(100, 0))) {
    ctx.autosave();
    try {
      ctx.exportJob.start(ctx.session->latestStages(), r);
    } catch (const std::exception& e) {  // an output that cannot be written: said before rendering
      ctx.reportError(std::string("Could not export:\n") + e.what());
    }
    ctx.exportDialogOpen = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(100, 0))) {
    ctx.exportDialogOpen = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace

void drawDialogs(EditorContext& ctx) {
  if (const auto result = ctx.exportJob.takeResult()) {
    if (result->problem()) ctx.reportError(result->message);
    else ctx.lastMessage = result->message;
  }
  drawFileDialog(ctx);
  drawUnsavedPrompt(ctx);
  drawExportDialog(ctx);
  drawRecoveryPrompt(ctx);
  drawErrors(ctx);
}

}  // namespace glow::ui
