#include "strands/root_distribution.h"

#include <algorithm>

#include "core/rng.h"

namespace glow {

RootDistribution buildRootDistribution(const SurfaceSharpness& s, double lambda) {
  RootDistribution d;
  const double cut = lambda * s.mean;
  for (size_t v = 0; v < s.sharpness.size(); ++v) {
    const double x = s.sharpness[v];
    if (x > 0.0 && x >= cut) {
      d.candidates.push_back(static_cast<uint32_t>(v));
      d.total += x;
      d.cdf.push_back(d.total);
    }
  }
  for (double& c : d.cdf) c /= d.total;
  if (!d.cdf.empty()) d.cdf.back() = 1.0;
  return d;
}

std::vector<uint32_t> sampleRoots(const RootDistribution& d, size_t count, uint64_t seed) {
  std::vector<uint32_t> roots;
  if (d.empty()) return roots;
  roots.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    // 53-bit uniform in [0, 1) from the hashed key.
    const double u = static_cast<double>(hashKey(seed, i, 0x524f4f54u) >> 11) * 0x1.0p-53;
    const size_t k = std::upper_bound(d.cdf.begin(), d.cdf.end(), u) - d.cdf.begin();
    roots.push_back(d.candidates[std::min(k, d.candidates.size() - 1)]);
  }
  return roots;
}

}  // namespace glow
