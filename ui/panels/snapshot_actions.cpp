// Taking and restoring snapshots (editor/snapshots.h), shared by the K key, the buttons and the
// script.
#include "panels/panels.h"

namespace glow::ui {

void takeSnapshot(EditorContext& ctx) {
  if (ctx.shownImage.width < 1) {
    ctx.reportError("snapshot: the viewport has no image yet");
    return;
  }
  const Snapshot& s = ctx.snapshots.take(ctx.shownImage, ctx.document.scene(), ctx.shownSamples);
  ctx.lastMessage = "snapshot " + s.label;
}

void restoreSnapshot(EditorContext& ctx, size_t index) {
  const auto& list = ctx.snapshots.list();
  if (index >= list.size()) {
    ctx.reportError("restore: there is no snapshot " + std::to_string(index + 1));
    return;
  }
  ctx.document.apply(list[index].scene);  // one undo step
  ctx.lastMessage = "restored the preset of snapshot " + list[index].label;
}

}  // namespace glow::ui
