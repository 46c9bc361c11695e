#pragma once
// The floating-point environment Glow computes in, whatever the calling thread's: IEEE 754 as a
// new thread starts with it (round to nearest, every exception masked), subnormals kept or flushed.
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

// Kept: IEEE 754 (the denoiser, whose variances reach the subnormal range). Flushed: subnormal
// results and inputs taken as zero (flush-to-zero and denormals-are-zero), as Embree asks of the
// threads that trace rays, for speed; the renderer's tiles, where nothing is that small on purpose.
enum class Subnormals { Kept, Flushed };

class ScopedFloatEnvironment {
 public:
#if defined(__x86_64__) || defined(_M_X64)
  explicit ScopedFloatEnvironment(Subnormals subnormals = Subnormals::Kept) : saved_(_mm_getcsr()) {
    const unsigned mode = kIeeeMxcsr | (subnormals == Subnormals::Flushed ? kFlushSubnormals : 0u);
    _mm_setcsr(mode | (saved_ & kExceptionFlags));
  }
  ~ScopedFloatEnvironment() { _mm_setcsr(saved_ | (_mm_getcsr() & kExceptionFlags)); }
#else
  explicit ScopedFloatEnvironment(Subnormals = Subnormals::Kept) { std::fegetenv(&saved_); std::fesetenv(FE_DFL_ENV); }
  ~ScopedFloatEnvironment() { std::fesetenv(&saved_); }
#endif
  ScopedFloatEnvironment(const ScopedFloatEnvironment&) = delete;
  ScopedFloatEnvironment& operator=(const ScopedFloatEnvironment&) = delete;

 private:
#if defined(__x86_64__) || defined(_M_X64)
  // MXCSR: every exception masked (0x1f80), round to nearest, no flush-to-zero (bit 15) or
  // denormals-are-zero (bit 6); the sticky exception flags (bits 0-5) are left as they are.
  static constexpr unsigned kIeeeMxcsr = 0x1f80u, kExceptionFlags = 0x3fu, kFlushSubnormals = 0x8040u;
  unsigned saved_;
#else
  std::fenv_t saved_;
#endif
};

}  // namespace glow
