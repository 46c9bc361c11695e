#include "discharge/solve_summary.h"

namespace glow {

SolveSummary summarizeSolve(const GlowField& field) {
  SolveSummary s;
  s.all = field.diagnostics();
  for (size_t i = 0; i < field.strandCount(); ++i) {
    const GlowStrand& g = field.strand(i);
    const StrandDiagnostics& d = g.diagnostics;
    s.flaggedStrands += d.clamped || d.unstable || d.stepLimit || d.inaccurate;
    if (g.degenerate()) ++s.skipped;
    else ++s.strands;
  }
  s.totalPower = field.totalPower();
  return s;
}

}  // namespace glow
