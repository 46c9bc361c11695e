#pragma once
// Scripted mode (`glow-editor --script FILE`): drives the real window the way a user would, for
// the GUI test and for reproducible screenshots. One command a line, '#' starts a comment:
//
//   set /json/pointer VALUE    edit the scene through its preset JSON, exactly as glow's --set
//                              (io/preset_edit.h: validated like a load; a bare word is a string)
//   display BUFFER             beauty | denoised | albedo | normal | depth | sharpness
//   overlay on|off             the strand overlay
//   trade_plot on|off          opens or closes the solver's Speed and accuracy plot
//   select mesh|strand N       select in the outliner
//   wait_passes N              until the viewport shows >= N full-resolution spp of the newest edit
//   wait_frames N              N more UI frames
//   wait_seconds S
//   screenshot FILE.png        the whole window, as drawn
//   save FILE.json | open FILE.json | new | undo | redo
//   add_mesh KIND              Add > Procedural Mesh (cube, chamfered_box, gear, star_prism, ...)
//   export FILE.exr SPP WxH    background export; waits until it is written
//   export_film FILE.exr       File > Save Viewport Film as EXR; waits until it is written
//   drag_orbit DX DY N         a middle-button orbit by (DX, DY) pixels a frame for N frames,
//                              through the viewport's own mouse handling; the button stays held
//   drag_mesh G|R|S DX DY N    the selected mesh's move / turn / scale gizmo, the mouse moving
//                              (DX, DY) pixels a frame for N frames; held until release
//   release                    lets go of the drag (confirms a gizmo)
//   log LABEL                  one JSON line on stdout: generation, spp, restarts, stage counters,
//                              whether the proxy is on screen, errors, the mesh count, whether
//                              the studio lights the scene, the status bar's last message, the
//                              process id, recovery files offered
//   autosave                   write the recovery file now (document/recovery.h)
//   recovery restore|discard   answer the offer of a left-over recovery file
//   frame_times FILE.json      median and 99th percentile of the UI frame times so far, and of
//                              the drag proxy's draw times
//   reset_frame_times | max_samples N
//   snapshot                   what K and the Snapshot button do: keep the viewport's image and preset
//   compare off|split|difference [A B [GAIN]]   A/B: snapshot numbers as labelled (1, 2, ...) or live
//   divider X                  the split's divider at X (0..1 of the width), as a drag would put it
//   restore_snapshot N         snapshot #N's preset back as the scene (one undoable edit)
//   wedge_axis POINTER VALUES  what "Wedge this" does, with values as --vary takes them (10,30 or log:1:100:5)
//   wedge_quality WxH SPP      the Wedge panel's preview quality
//   wedge_start | wait_wedge   the panel's Render button; wait until every cell is filled
//   wedge_adopt N              a click on cell N of the contact sheet (one undoable edit)
//   wedge_export_png FILE | wedge_export_command FILE   the sheet's two exports
//   quit
//
// A failing command (bad pointer, invalid value, timeout) ends the script with exit code 1.
#include <string>
#include <vector>

#include "editor/editor_context.h"
#include "script/script_parser.h"

namespace glow::ui {

class ScriptRunner {
 public:
  // Throws GlowError naming the file and line of a command it does not know.
  static ScriptRunner load(const std::string& path);

  // Runs commands until one has to wait for later frames. `screenshotPath` is set when the
  // app must capture the window after this frame is drawn.
  void step(EditorContext& ctx, std::string& screenshotPath);
  bool finished() const { return finished_; }
  int exitCode() const { return exitCode_; }

 private:
  using Command = ScriptCommand;
  // True when the command is done; false to be called again next frame.
  bool run(EditorContext& ctx, const Command& c, std::string& screenshotPath);
  void fail(const Command& c, const std::string& why);

  std::string file_;
  std::vector<Command> commands_;
  size_t next_ = 0;
  bool started_ = false;  // the current command has begun (for waits)
  double waitUntil_ = 0.0;
  int framesLeft_ = 0;
  bool finished_ = false;
  int exitCode_ = 0;
};

}  // namespace glow::ui
