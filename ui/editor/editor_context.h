#pragma once
// What the editor's panels share: the document, the live session, the selection, the viewport's
// display choices, open dialogs and the background export. Panels are free functions that take
// this context; none of them ever waits for the worker threads.
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/recovery.h"
#include "document/scene_document.h"
#include "editor/export_job.h"
#include "editor/snapshots.h"
#include "editor/trade_job.h"
#include "editor/wedge_job.h"
#include "pipeline/live_session.h"
#include "viewport/display_image.h"
#include "viewport/drag_pacer.h"

struct GLFWwindow;

namespace glow::ui {

// What is selected in the outliner: a mesh, a hand-drawn strand, or nothing.
struct Selection {
  enum class Kind { None, Mesh, Strand } kind = Kind::None;
  size_t index = 0;
};

// A file dialog request: what it is for and the path typed so far.
struct FileDialog {
  enum class Purpose { None, OpenPreset, SavePresetAs, AddMesh, ExportExr, ExportPng, ExportFilm } purpose = Purpose::None;
  std::string path;
  std::string directory;
  bool justOpened = false;
};

// An action waiting for the user to decide what to do with unsaved changes.
struct PendingAction {
  enum class Kind { None, Quit, Open, New } kind = Kind::None;
  std::string path;  // for Open
};

// A mesh file being read in the background (Add > Mesh File, drag and drop): the UI never waits
// for it; it joins the scene, framed and lit (document/look_dev_defaults.h), when it is read.
struct MeshImport {
  std::string path;
  std::future<TriangleMesh> mesh;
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
  TradeJob tradeJob;              // the solve's speed-versus-accuracy trade (panels/trade_plot.h)
  std::optional<SolverSettings> longSolveChoice;  // a clicked trade point waiting for "Solve"
  std::string longSolveText;
  // The trade plot is closed until opened (its measurement costs a core for a few seconds after
  // each physics edit); the script's `trade_plot on|off` opens or closes it.
  std::optional<bool> tradePlotOpenRequest;
  bool exportDialogOpen = false;
  std::vector<std::string> errors;  // shown in the error popup, oldest first
  std::string lastMessage;          // the last informational message (an export finished)
  std::string pngExportPath;        // set by the PNG dialog; the viewport writes it next frame
  bool quitRequested = false;       // closes without asking (after the prompt, or a script)
  bool scriptMode = false;
  bool scriptExportStarted = false;
  // A drag the script performs through the viewport's own mouse handling: a middle-button orbit
  // (drag_orbit) or the selected mesh's G / R / S gizmo (drag_mesh), by (dx, dy) pixels a frame
  // for `frames` frames, then held until release (which confirms a gizmo).
  struct ScriptedDrag {
    bool held = false;
    float dx = 0, dy = 0;
    int frames = 0;
    char gizmo = 0;  // 'G', 'R', 'S'; 0 for an orbit
  } scriptedDrag;
  uint64_t submittedGeneration = 0;
  uint64_t submittedRevision = 0;   // the document revision last handed to the session
  DragPacer drag;                   // camera and gizmo drags: proxy or path tracer
  std::vector<MeshImport> imports;
  std::vector<double> frameTimesMs; // UI frame times, for the scripted report
  std::vector<double> proxyFrameMs; // time to draw the drag proxy (CPU + GL until finished)
  std::vector<double> proxyCpuMs;   // the process's CPU time in those draws (the UI and GL threads)
  bool proxyShownLastFrame = false; // the viewport showed the proxy, not a traced pass
  // Autosave (document/recovery.h): this session's recovery file, and the left-over ones of
  // sessions that did not end cleanly, offered at start until restored or discarded.
  RecoverySession* recovery = nullptr;
  std::vector<RecoveredScene> recoveryOffer;
  double autosaveSeconds = 30.0;
  double lastAutosave = 0.0;        // glfwGetTime() of the last autosave

  void reportError(const std::string& message) { errors.push_back(message); }
  // Before risky work (open, add a mesh, export) and on the timer: write the recovery file.
  void autosave() {
    if (recovery && !recovery->autosave(document)) lastMessage = recovery->error();
  }
};

}  // namespace glow::ui
