#pragma once
// What the editor's panels share: the document, the live session, the selection, the viewport's
// display choices, open dialogs and the background export. Panels are free functions that take
// this context; none of them ever waits for the worker threads.
#include <memory>
#include <string>
#include <vector>

#include "document/scene_document.h"
#include "editor/export_job.h"
#include "editor/snapshots.h"
#include "editor/wedge_job.h"
#include "pipeline/live_session.h"
#include "render/tonemap.h"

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
  ToneCurve curve = ToneCurve::AcesFitted;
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

// The Wedge panel's fields; "Wedge this" (right click on a numeric or enum property) adds an axis.
struct WedgePanelState {
  bool open = false;        // the Wedge window
  bool sheetOpen = false;   // the contact-sheet window
  std::vector<WedgeAxisField> axes;
  bool zip = false;
  int width = 160, height = 90;  // preview quality
  int spp = 16;
  bool bySeconds = false;
  double seconds = 2.0;
  std::string pngPath = "sheet.png";
  std::string command;       // the last exported glow wedge command line
  std::string message;       // the last outcome (exported, adopted, ...)
  int hoveredCell = -1;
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
  Snapshots snapshots;          // the viewport's A/B snapshots
  DisplayImage shownImage;      // the viewport's live image as last shown (what a snapshot keeps)
  int shownSamples = 0;
  WedgePanelState wedge;
  WedgeJob wedgeJob;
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
