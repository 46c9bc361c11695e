#pragma once
// The error of a strand table's dense output between its nodes, estimated from the table alone
// (no coefficient is evaluated): on each piece of the dense output (strand_table.h), its cubic
// Hermite against the quintic Hermite through the piece's ends and the next end on either side
// (values and slopes at three points). Where the data are smooth the quintic is two orders more
// accurate, so the difference is the cubic's error to leading order (h^4 f^(4) / 384 at the
// middle); a knot (a kink of k) bounds the smooth run a neighbour may come from. Measured as
// accurate_solve.h judges a table: Q against Q(L), w^2 relative, and Gamma relative where it is
// visible, at the middle of every piece (where the cubic's error kernel t^2 (1 - t)^2 peaks).
#include "discharge/strand_table.h"

namespace glow {

// The largest estimated relative error; infinite for a table of one interval and no knot (a
// single piece has no neighbour to compare with).
double denseOutputError(const StrandTable& table);

}  // namespace glow
