#pragma once
// How much memory one run may use, and the check every allocation sized by the user's input
// makes before it allocates (issue 19: settings inside their documented ranges must not end in
// std::bad_alloc after minutes and gigabytes, but in an up-front refusal naming the setting).
//
// The budget is half of the memory this process can have: the smaller of physical memory and the
// cgroup's memory.max, or three quarters of the address-space limit (ulimit -v) when that is
// smaller. GLOW_MEMORY_LIMIT (bytes, or with a K/M/G/T suffix, powers of 1024) replaces it.
#include <cstdint>
#include <string>

namespace glow {

struct MemoryBudget {
  uint64_t bytes = 0;
  std::string source;  // how it was chosen, for the refusal message
};

// Computed on each call (cheap), so a test or a long-lived editor sees the current limits.
MemoryBudget memoryBudget();

// Throws GlowError "<what> needs <bytes>; the memory budget is <budget> (<source>; set
// GLOW_MEMORY_LIMIT to change it)" when `bytes` exceeds the budget. `what` names the setting.
void requireMemory(uint64_t bytes, const std::string& what);

// count * each, saturating at UINT64_MAX (a header count times an element size cannot wrap).
uint64_t bytesFor(uint64_t count, uint64_t each);
uint64_t addBytes(uint64_t a, uint64_t b);

// "1.5 GiB", "640 KiB", "17 bytes".
std::string formatBytes(uint64_t bytes);

// Parses "2G", "512M", "1073741824", "1.5G"; 0 for text that is not a size.
uint64_t parseByteSize(const std::string& text);

}  // namespace glow
