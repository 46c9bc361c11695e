// The editor's background work runs at the niceness it is given (pipeline/background_priority.h):
// 19 by default, so the window stays responsive, or what `glow-editor --background-nice` sets
// (the window tests run it at 0). Read back with getpriority on the thread itself.
#include "pipeline/background_priority.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <thread>

namespace glow {
namespace {

// The niceness a fresh thread has after lowering itself.
int nicenessOfALoweredThread() {
  int niceness = -100;
  std::thread([&] {
    lowerThisThreadsPriority();
    niceness = getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
  }).join();
  return niceness;
}

TEST(BackgroundPriority, ThreadsTakeTheNicenessTheEditorWasGiven) {
  EXPECT_EQ(backgroundNiceness(), 19);
  EXPECT_EQ(nicenessOfALoweredThread(), 19);
  setBackgroundNiceness(7);
  EXPECT_EQ(nicenessOfALoweredThread(), 7);
  setBackgroundNiceness(40);  // clamped into 0 .. 19
  EXPECT_EQ(backgroundNiceness(), 19);
  setBackgroundNiceness(-3);
  EXPECT_EQ(backgroundNiceness(), 0);
  setBackgroundNiceness(19);
}

}  // namespace
}  // namespace glow
