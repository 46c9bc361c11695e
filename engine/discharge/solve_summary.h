#pragma once
// One line about a whole solve: what `glow solve` prints, what wedge.json records per point and
// what the Python module returns beside the per-strand table.
#include <array>
#include <cstdint>
#include <string>

#include "discharge/glow_field.h"

namespace glow {

struct SolveSummary {
  int64_t strands = 0;         // solved (non-degenerate) strands
  int64_t skipped = 0;         // zero-length strands
  int64_t flaggedStrands = 0;  // clamped, unstable, out of step budget or inaccurate
  double totalPower = 0.0;
  StrandDiagnostics all;       // merged over every strand
  // Solved strands by the reason for their solve (diagnostics.h): all Given without a target.
  std::array<int64_t, kSolverChoiceCount> choices{};
};

SolveSummary summarizeSolve(const GlowField& field);
// "as set" when no strand had a target; else each reason with its strand count, "; "-separated.
std::string describeChoices(const SolveSummary& s);

}  // namespace glow
