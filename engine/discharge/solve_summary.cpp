#include "discharge/solve_summary.h"

namespace glow {

SolveSummary summarizeSolve(const GlowField& field) {
  SolveSummary s;
  s.all = field.diagnostics();
  for (size_t i = 0; i < field.strandCount(); ++i) {
    const GlowStrand& g = field.strand(i);
    const StrandDiagnostics& d = g.diagnostics;
    s.flaggedStrands += d.clamped || d.unstable || d.stepLimit || d.inaccurate;
    if (g.degenerate()) {
      ++s.skipped;
    } else {
      ++s.strands;
      ++s.choices[static_cast<size_t>(d.choice)];
    }
  }
  s.totalPower = field.totalPower();
  return s;
}

std::string describeChoices(const SolveSummary& s) {
  std::string out;
  for (int c = 0; c < kSolverChoiceCount; ++c) {
    if (s.choices[static_cast<size_t>(c)] == 0) continue;
    out += (out.empty() ? "" : "; ") + std::to_string(s.choices[static_cast<size_t>(c)]) + " " +
           describeChoice(static_cast<SolverChoice>(c));
  }
  return out.empty() ? "as set" : out;
}

}  // namespace glow
