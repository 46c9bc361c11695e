#pragma once
// Row-parallel loops of the denoiser (TBB, DESIGN.md "Threading").
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/float_environment.h"

namespace glow::denoiser {

// Runs rowBody(y) for y in [0, height) on the worker pool. Every pass of the denoiser computes a
// row from inputs it only reads, without sums across rows, so the result does not depend on how
// TBB splits the rows or on the thread count. Each chunk of rows runs in the denoiser's own
// floating-point environment, not in the one TBB gives the task (core/float_environment.h).
template <typename RowBody>
void forEachRow(int height, RowBody&& rowBody) {
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    const ScopedFloatEnvironment environment;
    for (int y = rows.begin(); y != rows.end(); ++y) rowBody(y);
  });
}

// forEachRow for a level whose taps are `stride` rows apart: rows are handed out in the order
// 0, stride, 2 stride, ..., 1, 1 + stride, ..., so that each row shares four of its five tap
// rows with the one before, which are still in cache.
template <typename RowBody>
void forEachRowInStrides(int height, int stride, RowBody&& rowBody) {
  // Rows y = residue + k stride; the first height % stride residues have one row more.
  const int shortChain = height / stride, longChains = height % stride;
  const int longChainRows = longChains * (shortChain + 1);
  forEachRow(height, [&](int t) {
    const bool inLongChain = t < longChainRows;  // always so when shortChain is 0
    const int residue =
        inLongChain ? t / (shortChain + 1) : longChains + (t - longChainRows) / shortChain;
    const int k = inLongChain ? t % (shortChain + 1) : (t - longChainRows) % shortChain;
    rowBody(residue + k * stride);
  });
}

}  // namespace glow::denoiser
