#include "core/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string_view>

#include "core/error.h"

namespace glow {

namespace {

constexpr uint64_t kUnlimited = std::numeric_limits<uint64_t>::max();

uint64_t physicalMemory() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? static_cast<uint64_t>(pages) * static_cast<uint64_t>(size) : kUnlimited;
}

// cgroup v2: memory.max of the group this process is in ("max" or a byte count).
uint64_t cgroupLimit() {
  std::ifstream self("/proc/self/cgroup");
  std::string line, group;
  while (std::getline(self, line))
    if (line.rfind("0::", 0) == 0) group = line.substr(3);
  if (group.empty()) return kUnlimited;
  std::ifstream max("/sys/fs/cgroup" + group + "/memory.max");
  std::string value;
  if (!(max >> value) || value == "max") return kUnlimited;
  const uint64_t bytes = std::strtoull(value.c_str(), nullptr, 10);
  return bytes > 0 ? bytes : kUnlimited;
}

uint64_t addressSpaceLimit() {
  rlimit r{};
  if (getrlimit(RLIMIT_AS, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return kUnlimited;
  return static_cast<uint64_t>(r.rlim_cur);
}

}  // namespace

uint64_t bytesFor(uint64_t count, uint64_t each) {
  if (each != 0 && count > kUnlimited / each) return kUnlimited;
  return count * each;
}

uint64_t addBytes(uint64_t a, uint64_t b) { return a > kUnlimited - b ? kUnlimited : a + b; }

uint64_t parseByteSize(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(value) || value <= 0.0) return 0;
  const std::string_view suffix(end);
  double scale = 1.0;
  if (suffix.empty() || suffix == "B") scale = 1.0;
  else if (suffix == "K" || suffix == "KiB") scale = 1024.0;
  else if (suffix == "M" || suffix == "MiB") scale = 1024.0 * 1024.0;
  else if (suffix == "G" || suffix == "GiB") scale = 1024.0 * 1024.0 * 1024.0;
  else if (suffix == "T" || suffix == "TiB") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  else return 0;
  const double bytes = value * scale;
  return bytes >= 1.8e19 ? kUnlimited : static_cast<uint64_t>(bytes);
}

std::string formatBytes(uint64_t bytes) {
  if (bytes == kUnlimited) return "more than 16 EiB";
  static constexpr const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double v = static_cast<double>(bytes);
  int unit = -1;
  while (v >= 1024.0 && unit < 5) {
    v /= 1024.0;
    ++unit;
  }
  char text[32];
  std::snprintf(text, sizeof text, v < 10.0 ? "%.1f %s" : "%.0f %s", v, kUnits[unit]);
  return text;
}

MemoryBudget memoryBudget() {
  if (const char* env = std::getenv("GLOW_MEMORY_LIMIT"); env && *env) {
    const uint64_t bytes = parseByteSize(env);
    if (bytes == 0)
      throw GlowError(std::string("GLOW_MEMORY_LIMIT: expected a size such as 4G or 512M, got \"") + env + "\"");
    return {bytes, std::string("GLOW_MEMORY_LIMIT=") + env};
  }
  const uint64_t physical = physicalMemory(), cgroup = cgroupLimit(), space = addressSpaceLimit();
  MemoryBudget b;
  if (cgroup < physical) {
    b = {cgroup / 2, "half of the cgroup's memory.max, " + formatBytes(cgroup)};
  } else {
    b = {physical / 2, "half of the physical memory, " + formatBytes(physical)};
  }
  if (space != kUnlimited && space / 4 * 3 < b.bytes)
    b = {space / 4 * 3, "three quarters of the address-space limit (ulimit -v), " + formatBytes(space)};
  return b;
}

void requireMemory(uint64_t bytes, const std::string& what) {
  const MemoryBudget budget = memoryBudget();
  if (bytes <= budget.bytes) return;
  throw GlowError(what + " needs " + formatBytes(bytes) + " of memory; the memory budget is " +
                  formatBytes(budget.bytes) + " (" + budget.source + "; set GLOW_MEMORY_LIMIT to change it)");
}

}  // namespace glow
