#pragma once
// When the viewport shows the rasterised proxy and when the path tracer renders (Blender's
// viewport: solid shading while navigating, then a pixel-size start). While the camera or a
// gizmo moves, the renderer is held and the proxy follows the mouse in the same frame; once the
// drag pauses (no motion for kPauseSeconds) or ends, the edit goes to the renderer, which starts
// from its low-resolution preview and refines; the proxy stays up until the first traced pass
// of that edit arrives, so the image never jumps back to the old view. A pause is both time and
// frames without motion: one slow UI frame (a machine under load) is not a pause. Times in
// seconds, from any monotonic clock.
#include <cstdint>

namespace glow::ui {

class DragPacer {
 public:
  static constexpr double kPauseSeconds = 0.2;
  static constexpr int kPauseFrames = 3;

  // Called once a UI frame, before the frame's input is handled.
  void nextFrame() { ++framesSinceMove_; }
  // A drag step changed the scene this frame (an orbit, a pan, a wheel step, a gizmo move).
  void moved(double now);
  // The mouse button was released, or the gizmo confirmed or cancelled.
  void released();
  // The renderer has been handed the document as it is, as `generation` (called every frame the
  // renderer is not held, whether or not the frame submitted anything).
  void submitted(uint64_t generation);

  bool dragging() const { return dragging_; }
  // Hold the renderer: the scene is moving under the mouse.
  bool holdRenderer(double now) const { return moving(now); }
  // Show the proxy: moving, or the renderer has not yet shown the edit made by the drag.
  // `shownGeneration` is the generation of the frame on screen.
  bool showProxy(double now, uint64_t shownGeneration) const;

 private:
  bool moving(double now) const {
    return lastMove_ >= 0.0 && (now - lastMove_ < kPauseSeconds || framesSinceMove_ < kPauseFrames);
  }

  bool dragging_ = false;
  double lastMove_ = -1.0;
  int framesSinceMove_ = 0;
  bool awaiting_ = false;     // a drag's edit is on its way to the screen
  uint64_t awaitedGeneration_ = 0;
};

}  // namespace glow::ui
