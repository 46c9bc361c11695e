#pragma once
// Row-parallel loops of the denoiser (TBB, DESIGN.md "Threading").
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace glow::denoiser {

// Runs rowBody(y) for y in [0, height) on the worker pool. Every pass of the denoiser computes a
// row from inputs it only reads, without sums across rows, so the result does not depend on how
// TBB splits the rows or on the thread count.
template <typename RowBody>
void forEachRow(int height, RowBody&& rowBody) {
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) rowBody(y);
  });
}

}  // namespace glow::denoiser
