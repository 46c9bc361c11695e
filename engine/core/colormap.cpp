#include "core/colormap.h"

#include <algorithm>
#include <array>

namespace glow {

Vec3 viridis(double t) {
  static constexpr std::array<std::array<double, 3>, 9> kSamples = {{
      {0.267004, 0.004874, 0.329415},  // 0/8
      {0.282623, 0.140926, 0.457517},  // 1/8
      {0.253935, 0.265254, 0.529983},  // 2/8
      {0.206756, 0.371758, 0.553117},  // 3/8
      {0.163625, 0.471133, 0.558148},  // 4/8
      {0.127568, 0.566949, 0.550556},  // 5/8
      {0.134692, 0.658636, 0.517649},  // 6/8
      {0.266941, 0.748751, 0.440573},  // 7/8
      {0.993248, 0.906157, 0.143936},  // 8/8
  }};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8.0;
  const int i = std::min(static_cast<int>(t), 7);
  const double f = t - i;
  Vec3 out;
  for (int c = 0; c < 3; ++c) out[c] = (1.0 - f) * kSamples[i][c] + f * kSamples[i + 1][c];
  return out;
}

}  // namespace glow
