#include "discharge/solve_profile.h"

namespace glow {

std::vector<SolveProfileRow> solveProfile(const GlowField& field) {
  std::vector<SolveProfileRow> rows;
  for (size_t i = 0; i < field.strandCount(); ++i) {
    const GlowStrand& g = field.strand(i);
    if (g.degenerate()) continue;
    for (int64_t n = 0; n <= g.table.intervals(); ++n) {
      const double s = g.table.nodePosition(n);
      rows.push_back({i, n, s, field.profile(i, s)});
    }
  }
  return rows;
}

}  // namespace glow
