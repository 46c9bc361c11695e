#pragma once
// Per-mesh strand generation settings (MODEL.md section 1). Lengths are world units; jitters
// are fractions of the strand length L.
#include <cstdint>

#include "core/field_range.h"

namespace glow {

struct StrandSettings {
  int64_t count = 0;            // number of strands sampled on this mesh (0: none)
  double threshold = 1.0;       // lambda: keep S(v) >= lambda * mean(S) (supplement: lambda = 1)
  double length = 0.25;         // L before jitter
  double length_jitter = 0.0;   // L' = L (1 + length_jitter * u), u uniform in [-1, 1]
  double control_jitter = 0.0;  // P1, P2 move by control_jitter * L' * (a point in the unit ball)
  double end_jitter = 0.0;      // P3 moves by end_jitter * L' * (a point in the unit ball)
  uint64_t seed = 1;

  template <class V> void visitFields(V&& v) {
    v("count", count, Range{0, 10'000'000}, "strands sampled on this mesh (0: none)");
    v("threshold", threshold, Range{0.0, 1000.0}, "lambda: vertices with S(v) < lambda * mean(S) are masked (supplement: 1)");
    v("length", length, Range{1e-9, 1e6}, "world units: strand length L before jitter");
    v("length_jitter", length_jitter, Range{0.0, 0.99}, "fraction: L' = L (1 + j u), u uniform in [-1, 1]");
    v("control_jitter", control_jitter, Range{0.0, 10.0}, "fraction of L': P1 and P2 move by up to this times L'");
    v("end_jitter", end_jitter, Range{0.0, 10.0}, "fraction of L': P3 moves by up to this times L'");
    v("seed", seed, "random seed of roots and jitter");
  }
  bool operator==(const StrandSettings&) const = default;
};

}  // namespace glow
