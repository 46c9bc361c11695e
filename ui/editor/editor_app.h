#pragma once
// The editor's main loop: GLFW window, OpenGL 3.3 core, Dear ImGui; the live session on its
// worker thread; panels, viewport and dialogs each frame; the optional script.
#include <optional>
#include <string>

namespace glow::ui {

struct EditorOptions {
  std::string preset;      // empty: the default scene in resources/
  std::string script;      // --script FILE
  int width = 1600, height = 900;
  bool ignoreRecovery = false;  // --no-recovery: do not offer left-over recovery files
};

// Returns the process exit code.
int runEditor(const EditorOptions& options);

}  // namespace glow::ui
