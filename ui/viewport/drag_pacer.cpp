#include "viewport/drag_pacer.h"

namespace glow::ui {

void DragPacer::moved(double now) {
  dragging_ = true;
  lastMove_ = now;
  framesSinceMove_ = 0;
  awaiting_ = true;
  awaitedGeneration_ = UINT64_MAX;  // until the moved scene is submitted
}

void DragPacer::released() {
  dragging_ = false;
  lastMove_ = -1.0;
}

void DragPacer::submitted(uint64_t generation) {
  // Only the first submission after a move carries the drag's edit; later edits (a slider) do
  // not bring the proxy back.
  if (awaiting_ && awaitedGeneration_ == UINT64_MAX) awaitedGeneration_ = generation;
}

bool DragPacer::showProxy(double now, uint64_t shownGeneration) const {
  if (moving(now)) return true;
  return awaiting_ && shownGeneration < awaitedGeneration_;
}

}  // namespace glow::ui
