#pragma once
// The editor's panels, one function each (Polyscope style: a small app whose files show its
// structure). Each draws into the current frame and edits the document through the context.
#include "editor/editor_context.h"

namespace glow::ui {

// Layout of the main window: menu bar on top, outliner and properties on the sides, the viewport
// in the middle, the status bar at the bottom (Blender's arrangement).
struct WindowLayout {
  float menuHeight = 0, statusHeight = 0, leftWidth = 0, rightWidth = 0, width = 0, height = 0;
};

void drawMenuBar(EditorContext& ctx);
void drawOutliner(EditorContext& ctx, const WindowLayout& layout);
void drawProperties(EditorContext& ctx, const WindowLayout& layout);
void drawStatusBar(EditorContext& ctx, const WindowLayout& layout);
void drawDialogs(EditorContext& ctx);

// Document actions shared by menus, shortcuts, drag-and-drop and scripts.
void openPreset(EditorContext& ctx, const std::string& path, bool askIfDirty = true);
bool savePreset(EditorContext& ctx, const std::string& path);   // false (and an error) on failure
// Reads the file in the background; finishMeshImports (every frame) adds it when read.
void addMeshFile(EditorContext& ctx, const std::string& path);
void finishMeshImports(EditorContext& ctx);
// Adds a mesh with the look-dev defaults (framed, lit: document/look_dev_defaults.h).
void addMesh(EditorContext& ctx, SceneMesh mesh, const TriangleMesh& geometry);
// File > New: the new-scene template, framed and lit.
void newDocument(EditorContext& ctx, bool askIfDirty = true);
void requestQuit(EditorContext& ctx);
// The first offered recovery file (EditorContext::recoveryOffer): restored into the document
// (unsaved, its meshes loaded by the live session), or removed.
void restoreRecovery(EditorContext& ctx);
void discardRecovery(EditorContext& ctx);
void handleShortcuts(EditorContext& ctx);

// Snapshots (editor/snapshots.h): the viewport as shown now, with its preset (key K, the button,
// the script's `snapshot`); a snapshot's preset back as one undoable edit.
void takeSnapshot(EditorContext& ctx);
void restoreSnapshot(EditorContext& ctx, size_t index);

// The Wedge panel's actions (panels/wedge_panel.h draws it). "Wedge this": adds (or replaces) the axis of `pointer`, with values to start from.
void wedgeThis(EditorContext& ctx, const WedgeAxisField& axis);
bool startWedge(EditorContext& ctx);                     // false (and an error) for a bad value
// The solve trade's plot (panels/trade_plot.h): choosing a point sets the scene's solver to it
// as one undoable edit, unless its solve will take long (kLongSolveMs): then it waits in
// ctx.longSolveChoice for confirmLongSolve (the dialog's "Solve with it") and returns false.
bool chooseTradePoint(EditorContext& ctx, const SolveTrade& trade, const TradePoint& point);
void confirmLongSolve(EditorContext& ctx);
bool adoptWedgeCell(EditorContext& ctx, size_t point);   // the cell's values, one undoable edit
bool exportWedgeSheet(EditorContext& ctx, const std::string& path);
bool exportWedgeCommand(EditorContext& ctx, const std::string& path);  // also ctx.wedge.command

// The scene the panels edit this frame: a copy, written back (as one undo step per gesture) by
// commitWorkingScene when a widget changed it.
void commitWorkingScene(EditorContext& ctx, const Scene& working, bool changed);

}  // namespace glow::ui
