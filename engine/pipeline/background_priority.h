#pragma once
// Background work of the editor (the live session's renders, the Wedge panel's points) runs at a
// lower priority than the UI thread, so the window stays responsive on a machine whose cores the
// renderer would otherwise fill (DESIGN.md: the UI thread never waits for rendering). Threads
// keep their full speed when the UI is idle.
#include <functional>

namespace glow {

// Lowers the calling thread's priority (Linux nice 19 for this thread only).
void lowerThisThreadsPriority();

// Runs `work` on the calling thread (lowered) inside a TBB arena whose worker threads are all
// lowered too when they join it, so parallel renders inside `work` run in the background.
void runInBackground(const std::function<void()>& work);

}  // namespace glow
