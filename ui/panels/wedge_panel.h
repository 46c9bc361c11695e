#pragma once
// The Wedge panel (a window: the axes "Wedge this" added, their values as a list or a lin/log
// range, the preview quality, Render and Cancel) and the contact-sheet window, which fills cell
// by cell while the points render in the background (editor/wedge_job.h); clicking a cell adopts
// its values as one undoable edit, and the sheet exports as a PNG and as the `glow wedge` command
// line that renders it on a farm. The actions are in panels.h, shared with the script.
#include <memory>

#include "editor/editor_context.h"
#include "viewport/gl_texture.h"

namespace glow::ui {

class WedgeWindows {
 public:
  void draw(EditorContext& ctx);

 private:
  void drawPanel(EditorContext& ctx);
  void drawSheet(EditorContext& ctx);
  GlTexture texture_;
  std::shared_ptr<const WedgeSheet> shown_;
};

}  // namespace glow::ui
