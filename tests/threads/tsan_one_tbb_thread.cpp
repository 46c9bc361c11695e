// Linked into the ThreadSanitizer test binary only (tests/CMakeLists.txt). Debian's TBB and
// Embree are not built with TSan, so it cannot see how they hand work between their threads: with
// their workers running, 15 of 20 tests stopped at reports inside TBB's headers (blocked_range's
// split, the partitioner's steal flag) and Embree's allocations, none in Glow's code. With TBB
// limited to one thread, parallel_for bodies and Embree's builds run on the thread that calls
// them, and TSan checks the threads Glow itself starts: the live session's worker against the
// UI-side readers and edits, the editor's export thread, the cancel and signal flags
// (docs/testing.md "ThreadSanitizer").
#include <tbb/global_control.h>

namespace {
const tbb::global_control oneTbbThread(tbb::global_control::max_allowed_parallelism, 1);
}  // namespace
