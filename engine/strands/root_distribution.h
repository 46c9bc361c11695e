#pragma once
// Where strands start (MODEL.md section 1, steps 2-3): mask S(v) below lambda * mean(S), normalise
// the rest into a discrete distribution over vertices, and draw roots from it.
#include <cstdint>
#include <vector>

#include "strands/sharpness.h"

namespace glow {

struct RootDistribution {
  std::vector<uint32_t> candidates;  // vertices that survive the mask, ascending
  std::vector<double> cdf;           // cdf[i] = sum_{k<=i} S(candidates[k]) / sum S; back() == 1
  double total = 0.0;                // sum of the surviving S

  bool empty() const { return candidates.empty(); }
  // Probability of drawing vertex candidates[i].
  double probability(size_t i) const { return cdf[i] - (i ? cdf[i - 1] : 0.0); }
};

// Keeps S(v) >= lambda * mean(S) and S(v) > 0; lambda = 1 is the supplement's choice.
RootDistribution buildRootDistribution(const SurfaceSharpness& sharpness, double lambda);

// Root i is found by inverting the CDF at a uniform number keyed by (seed, i): the roots do not
// depend on the thread count, and adding strands keeps the existing ones.
std::vector<uint32_t> sampleRoots(const RootDistribution& distribution, size_t count, uint64_t seed);

}  // namespace glow
