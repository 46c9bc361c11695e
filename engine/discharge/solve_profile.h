#pragma once
// The solved state of every strand at every table node: what `glow solve` writes as CSV and the
// Python module returns as arrays. The state comes through GlowField::profile, so in point-wise
// mode every row really integrates from the root, as the renderer's lookups would.
#include <cstdint>
#include <vector>

#include "discharge/glow_field.h"

namespace glow {

struct SolveProfileRow {
  size_t strand = 0;
  int64_t node = 0;
  double s = 0.0;  // arc length of the node
  StrandSample state;
};

// Rows strand by strand, nodes in order; degenerate (zero-length) strands have none.
std::vector<SolveProfileRow> solveProfile(const GlowField& field);

}  // namespace glow
