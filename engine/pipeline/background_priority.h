#pragma once
// Background work of the editor (the live session's renders, the Wedge panel's points) runs at a
// lower priority than the UI thread, so the window stays responsive on a machine whose cores the
// renderer would otherwise fill (DESIGN.md: the UI thread never waits for rendering). Threads
// keep their full speed when the UI is idle.
#include <functional>

namespace glow {

// The niceness background threads take (Linux nice, 0 .. 19, for the thread only): 19 unless the
// editor's --background-nice chose another (docs/editor.md). At 0 the editor's renders compete
// with other processes as equals: the window tests run so beside other tests (docs/testing.md).
// Values outside 0 .. 19 are clamped into it.
void setBackgroundNiceness(int niceness);
int backgroundNiceness();

// Lowers the calling thread's priority to backgroundNiceness().
void lowerThisThreadsPriority();

// Runs `work` on the calling thread (lowered) inside a TBB arena whose worker threads are all
// lowered too when they join it, so parallel renders inside `work` run in the background.
void runInBackground(const std::function<void()>& work);

}  // namespace glow
