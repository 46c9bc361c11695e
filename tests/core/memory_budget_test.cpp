// The memory budget (core/memory_budget.h) and the refusals it drives (issue 19): each one names
// the setting and the memory it would need, before anything is allocated.
#include <gtest/gtest.h>

#include <cstdlib>

#include "support/error_of.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "discharge/glow_field.h"
#include "io/mesh_readers/mesh_readers.h"
#include "render/film.h"

namespace glow {
namespace {

// Sets GLOW_MEMORY_LIMIT for one test and restores it.
struct BudgetOverride {
  explicit BudgetOverride(const char* value) {
    if (const char* old = std::getenv("GLOW_MEMORY_LIMIT")) saved = old;
    setenv("GLOW_MEMORY_LIMIT", value, 1);
  }
  ~BudgetOverride() {
    if (saved.empty()) unsetenv("GLOW_MEMORY_LIMIT");
    else setenv("GLOW_MEMORY_LIMIT", saved.c_str(), 1);
  }
  std::string saved;
};

using test::errorOf;

TEST(MemoryBudget, SizesParseAndPrint) {
  EXPECT_EQ(parseByteSize("2G"), uint64_t(2) << 30);
  EXPECT_EQ(parseByteSize("512M"), uint64_t(512) << 20);
  EXPECT_EQ(parseByteSize("1.5GiB"), uint64_t(3) << 29);
  EXPECT_EQ(parseByteSize("4096"), 4096u);
  EXPECT_EQ(parseByteSize("lots"), 0u);
  EXPECT_EQ(parseByteSize("-1G"), 0u);
  EXPECT_EQ(parseByteSize("2Q"), 0u);
  EXPECT_EQ(formatBytes(17), "17 bytes");
  EXPECT_EQ(formatBytes(uint64_t(3) << 29), "1.5 GiB");
  EXPECT_EQ(bytesFor(uint64_t(1) << 40, uint64_t(1) << 40), UINT64_MAX);
  EXPECT_EQ(addBytes(UINT64_MAX, 1), UINT64_MAX);
}

TEST(MemoryBudget, DefaultIsHalfThePhysicalMemoryOrLess) {
  unsetenv("GLOW_MEMORY_LIMIT");
  const MemoryBudget b = memoryBudget();
  const uint64_t physical = uint64_t(sysconf(_SC_PHYS_PAGES)) * uint64_t(sysconf(_SC_PAGESIZE));
  EXPECT_GT(b.bytes, 0u);
  EXPECT_LE(b.bytes, physical / 2);
  EXPECT_FALSE(b.source.empty());
}

TEST(MemoryBudget, TheOverrideIsUsedAndABadOneIsAnError) {
  {
    BudgetOverride limit("3M");
    EXPECT_EQ(memoryBudget().bytes, uint64_t(3) << 20);
    EXPECT_NE(errorOf([] { requireMemory(uint64_t(4) << 20, "the thing"); })
                  .find("the thing needs 4.0 MiB of memory; the memory budget is 3.0 MiB (GLOW_MEMORY_LIMIT=3M"),
              std::string::npos);
  }
  BudgetOverride bad("lots");
  EXPECT_NE(errorOf([] { memoryBudget(); }).find("GLOW_MEMORY_LIMIT: expected a size such as 4G"), std::string::npos);
}

TEST(MemoryBudget, EachAllocatorRefusesNamingItsSetting) {
  BudgetOverride limit("64M");
  EXPECT_NE(errorOf([] { Film film(4096, 4096); }).find("a 4096x4096 film (render.width x render.height, or --resolution) needs"),
            std::string::npos);
  EXPECT_NO_THROW(Film(64, 64));
  std::vector<DischargeSettings> settings(1000);
  for (auto& s : settings) s.solver.steps = 100000;
  EXPECT_NE(errorOf([&] { GlowField::requireMemoryFor(settings, [](const DischargeSettings& s) -> const DischargeSettings& { return s; }); })
                .find("solving 1000 strands with up to 100001 table nodes each (discharge.solver.steps = 100000)"),
            std::string::npos);
  // A PLY header that declares what the file could hold, but not the budget.
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3000000\nproperty uchar x\nproperty uchar y\n"
                    "property uchar z\nend_header\n";
  ply.append(9000000, '\0');
  EXPECT_NE(errorOf([&] { parsePly(ply, "big.ply"); }).find("big.ply: a mesh of 3000000 vertices and 0 triangles needs"),
            std::string::npos);
}

}  // namespace
}  // namespace glow
