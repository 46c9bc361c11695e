// When the viewport shows the drag proxy and when the path tracer runs (viewport/drag_pacer.h).
#include "viewport/drag_pacer.h"

#include <gtest/gtest.h>

namespace glow::ui {
namespace {

TEST(DragPacer, HoldsTheRendererWhileMovingAndResumesWhenTheDragPauses) {
  DragPacer p;
  EXPECT_FALSE(p.holdRenderer(0.0));
  EXPECT_FALSE(p.showProxy(0.0, 0));
  p.moved(1.0);
  EXPECT_TRUE(p.holdRenderer(1.0));
  EXPECT_TRUE(p.showProxy(1.05, 0));
  p.moved(1.1);
  EXPECT_TRUE(p.holdRenderer(1.1 + DragPacer::kPauseSeconds * 0.9)) << "still moving";
  // One slow frame is not a pause, however long it took.
  p.nextFrame();
  EXPECT_TRUE(p.holdRenderer(1.1 + DragPacer::kPauseSeconds * 5));
  // Button still held, no motion for the pause's time and frames: the renderer may run.
  for (int i = 1; i < DragPacer::kPauseFrames; ++i) p.nextFrame();
  EXPECT_FALSE(p.holdRenderer(1.1 + DragPacer::kPauseSeconds * 1.1));
  EXPECT_TRUE(p.dragging());
  // Until the moved scene is on screen, the proxy stays (no jump back to the old view).
  EXPECT_TRUE(p.showProxy(1.5, 7));
  p.submitted(8);
  EXPECT_TRUE(p.showProxy(1.5, 7));
  EXPECT_FALSE(p.showProxy(1.5, 8));
  // A later edit (a slider) does not bring the proxy back.
  p.submitted(9);
  EXPECT_FALSE(p.showProxy(1.6, 8));
}

TEST(DragPacer, ReleasingResumesAtOnce) {
  DragPacer p;
  p.moved(2.0);
  p.nextFrame();
  p.released();
  EXPECT_FALSE(p.dragging());
  EXPECT_FALSE(p.holdRenderer(2.01));
  EXPECT_TRUE(p.showProxy(2.01, 3)) << "the drag's scene is not on screen yet";
  p.submitted(4);
  EXPECT_FALSE(p.showProxy(2.02, 4));
}

TEST(DragPacer, ADragThatChangedNothingLeavesNoProxyBehind) {
  // G, then Esc: the scene is back as it was, nothing new is submitted, the traced frame of the
  // generation already on screen is the right one.
  DragPacer p;
  p.moved(3.0);
  p.nextFrame();
  p.released();
  p.submitted(6);  // the generation the renderer already has
  EXPECT_FALSE(p.showProxy(3.01, 6));
}

}  // namespace
}  // namespace glow::ui
