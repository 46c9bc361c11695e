#pragma once
// An allocator for the few large buffers that are written all over at once (the film's pixels):
// it asks Linux for transparent huge pages (madvise(MADV_HUGEPAGE); the kernel's default mode on
// Debian is "madvise"), so a 960x540 film's 174 MB faults in as 87 pages of 2 MB instead of 42k
// of 4 KB. Each of those faults costs microseconds on a virtual machine: a buffer of that size
// takes 0.41 s to value-initialise in 4 KB pages on this project's machine and 15 ms in huge ones
// (docs/renderer.md, Benchmarks: `render_bench --benchmark_filter=Film`). Below half a huge
// page, or where the kernel declines, it is plain memory; from there up the size rounds up to
// whole huge pages (at most twice what was asked: a one-value plane of a 960x540 film, 2.07 MB,
// takes one page of 2 MiB; of a 980x551 one, 2.16 MB, two).
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace glow {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr size_t kHugePage = size_t{2} << 20;
  static constexpr size_t kThreshold = kHugePage / 2;

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(size_t n) {
    if (n > static_cast<size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    const size_t bytes = n * sizeof(T);
    if (bytes < kThreshold) return static_cast<T*>(::operator new(bytes));
    const size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);  // a hint: refused, the pages are small ones
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) {
    if (n * sizeof(T) < kThreshold) ::operator delete(p);
    else std::free(p);
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

}  // namespace glow
