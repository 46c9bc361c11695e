#include "pipeline/background_priority.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>

#include <tbb/task_arena.h>
#include <tbb/task_scheduler_observer.h>

namespace glow {

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(leak_sanitizer)
#define GLOW_LEAK_SANITIZER 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(GLOW_LEAK_SANITIZER)
// oneTBB 2021.8 frees an observer's proxy lazily, from the worker thread that last held it; when
// that worker is parked at exit the 40-byte proxy is never freed (oneTBB PR #1410 discusses the
// same race behind its own leak warning). LeakSanitizer reads this hook at start-up, so every
// binary that runs work in the background gets the suppression, not only ctest.
extern "C" const char* __lsan_default_suppressions() { return "leak:tbb::detail::r1::observe\n"; }
#endif

namespace {

std::atomic<int> gBackgroundNiceness{19};

class BackgroundObserver : public tbb::task_scheduler_observer {
 public:
  explicit BackgroundObserver(tbb::task_arena& arena) : tbb::task_scheduler_observer(arena) { observe(true); }
  ~BackgroundObserver() override { observe(false); }
  void on_scheduler_entry(bool) override { lowerThisThreadsPriority(); }
};

}  // namespace

void setBackgroundNiceness(int niceness) { gBackgroundNiceness = std::clamp(niceness, 0, 19); }

int backgroundNiceness() { return gBackgroundNiceness; }

void lowerThisThreadsPriority() {
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), gBackgroundNiceness);
}

void runInBackground(const std::function<void()>& work) {
  lowerThisThreadsPriority();
  tbb::task_arena arena;
  BackgroundObserver observer(arena);
  arena.execute(work);
}

}  // namespace glow
