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

// Runs rowBody(y) for y in [0, height) on the worker pool, visiting rows a level's taps are
// `stride` rows apart in the order 0, stride, 2 stride, ..., then 1, 1 + stride, ...: each row
// then shares four of its five tap rows with the previous one, and they are still in cache.
template <typename RowBody>
void forEachRowInStrides(int height, int stride, RowBody&& rowBody) {
  const int shortChain = height / stride, longChains = height % stride;  // rows per residue
  const int longRows = longChains * (shortChain + 1);
  forEachRow(height, [&](int t) {
    const int residue =
        t < longRows ? t / (shortChain + 1) : longChains + (t - longRows) / shortChain;
    const int k = t < longRows ? t % (shortChain + 1) : (t - longRows) % shortChain;
    rowBody(residue + k * stride);
  });
}

}  // namespace glow::denoiser
