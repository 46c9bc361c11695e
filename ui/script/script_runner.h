#pragma once
// Scripted mode (`glow-editor --script FILE`): drives the real window the way a user would, for
// the GUI test and for reproducible screenshots. One command a line, '#' starts a comment:
//
//   set /json/pointer VALUE    edit the scene through its preset JSON, exactly as glow's --set
//                              (io/preset_edit.h: validated like a load; a bare word is a string)
//   display BUFFER             beauty | denoised | albedo | normal | depth | sharpness
//   overlay on|off             the strand overlay
//   select mesh|strand N       select in the outliner
//   wait_passes N              until the viewport shows >= N full-resolution spp of the newest edit
//   wait_frames N              N more UI frames
//   wait_seconds S
//   screenshot FILE.png        the whole window, as drawn
//   save FILE.json | open FILE.json | undo | redo
//   export FILE.exr SPP WxH    background export; waits until it is written
//   log LABEL                  one JSON line on stdout: generation, spp, stage counters, errors
//   frame_times FILE.json      median and 99th percentile of the UI frame times so far
//   quit
//
// A failing command (bad pointer, invalid value, timeout) ends the script with exit code 1.
#include <string>
#include <vector>

#include "editor/editor_context.h"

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
  struct Command {
    size_t line = 0;
    std::vector<std::string> words;
  };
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
