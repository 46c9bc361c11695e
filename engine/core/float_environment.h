#pragma once
// The floating-point environment Glow computes in, whatever the calling thread's: IEEE 754 as a
// new thread starts with it (round to nearest, subnormals kept, every exception masked).
//
// Why it is set rather than inherited: Embree's rtcCommitScene sets flush-to-zero and
// denormals-are-zero (MXCSR | 0x8040) while it builds, and a thread whose first TBB algorithm runs
// inside that keeps them in its TBB arena, whose tasks TBB then runs with the FP settings the
// arena captured (task_group_context::fp_settings), long after Embree has restored the thread's
// own MXCSR. So the same work ran with subnormals flushed when `glow render` started it from its
// main thread and kept when the editor's render thread did: the denoiser flushed its later levels'
// subnormal variances to zero and left those pixels unfiltered (docs/denoiser.md). Set for a
// scope, on the calling thread and in every task (render/renderer.cpp's tiles, the denoiser's
// rows); the caller's environment, with any exception flags raised meanwhile, comes back on exit.
#if defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#else
#include <cfenv>
#endif

namespace glow {

class ScopedFloatEnvironment {
 public:
#if defined(__x86_64__) || defined(_M_X64)
  ScopedFloatEnvironment() : saved_(_mm_getcsr()) { _mm_setcsr(kIeeeMxcsr | (saved_ & kExceptionFlags)); }
  ~ScopedFloatEnvironment() { _mm_setcsr(saved_ | (_mm_getcsr() & kExceptionFlags)); }
#else
  ScopedFloatEnvironment() { std::fegetenv(&saved_); std::fesetenv(FE_DFL_ENV); }
  ~ScopedFloatEnvironment() { std::fesetenv(&saved_); }
#endif
  ScopedFloatEnvironment(const ScopedFloatEnvironment&) = delete;
  ScopedFloatEnvironment& operator=(const ScopedFloatEnvironment&) = delete;

 private:
#if defined(__x86_64__) || defined(_M_X64)
  // MXCSR: every exception masked (0x1f80), round to nearest, no flush-to-zero (bit 15) or
  // denormals-are-zero (bit 6); the sticky exception flags (bits 0-5) are left as they are.
  static constexpr unsigned kIeeeMxcsr = 0x1f80u, kExceptionFlags = 0x3fu;
  unsigned saved_;
#else
  std::fenv_t saved_;
#endif
};

}  // namespace glow
