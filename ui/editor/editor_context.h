#pragma once
// What the editor's panels share: the document, the live session, the selection, the viewport's
// display choices, open dialogs and the background export. Panels are free functions that take
// this context; none of them ever waits for the worker threads.
#include <memory>
#include <string>
#include <vector>

#include "document/scene_document.h"
#include "editor/export_job.h"
#include "pipeline/live_session.h"

struct GLFWwindow;

namespace glow::ui {

enum class DisplayBuffer { Beauty, Denoised, Albedo, Normal, Depth, Sharpness };
inline constexpr const char* kDisplayNames[] = {"Beauty", "Denoised", "Albedo", "Normal", "Depth", "Sharpness"};

// What is selected in the outliner: a mesh, a hand-drawn strand, or nothing.
struct Selection {
  enum class Kind { None, Mesh, Strand } kind = Kind::None;
  size_t index = 0;
};

struct ViewportDisplay {
  DisplayBuffer buffer = DisplayBuffer::Denoised;
  // The OpenColorIO display and view of the beauty (render/colour_config.h); empty: the
  // config's defaults ($OCIO, else the built-in sRGB / ACES 1.0 - SDR Video).
  std::string display, view;
  bool showStrands = true;
  bool showRoots = true;
};

// A file dialog request: what it is for and the path typed so far.
struct FileDialog {
  enum class Purpose { None, OpenPreset, SavePresetAs, AddMesh, ExportExr, ExportPng } purpose = Purpose::None;
  std::string path;
  std::string directory;
  bool justOpened = false;
};

// An action waiting for the user to decide what to do with unsaved changes.
struct PendingAction {
  enum class Kind { None, Quit, Open, New } kind = Kind::None;
  std::string path;  // for Open
};

struct EditorContext {
  GLFWwindow* window = nullptr;
  SceneDocument document;
  LiveSession* session = nullptr;
  LiveSettings liveSettings;
  RecentFiles recent;
  Selection selection;
  ViewportDisplay display;
  FileDialog fileDialog;
  PendingAction pending;
  ExportJob exportJob;
  ExportRequest exportRequest;  // the export dialog's fields
  bool exportDialogOpen = false;
  std::vector<std::string> errors;  // shown in the error popup, oldest first
  std::string lastMessage;          // the last informational message (an export finished)
  std::string pngExportPath;        // set by the PNG dialog; the viewport writes it next frame
  bool quitRequested = false;       // closes without asking (after the prompt, or a script)
  bool scriptMode = false;
  bool scriptExportStarted = false;
  uint64_t submittedGeneration = 0;
  std::string submittedText;        // the scene text last handed to the session
  std::vector<double> frameTimesMs; // UI frame times, for the scripted report

  void reportError(const std::string& message) { errors.push_back(message); }
};

}  // namespace glow::ui
