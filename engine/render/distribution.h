#pragma once
// Piecewise-constant distributions over [0,1) and [0,1)^2 (pbrt-v4's PiecewiseConstant1D/2D,
// Sections A.4.2 and A.5.2): the environment map is importance-sampled with the
// 2D one, the glow's strands are chosen with the 1D one.
#include <cstddef>
#include <span>
#include <vector>

#include "core/math.h"

namespace glow {

class PiecewiseConstant1D {
 public:
  PiecewiseConstant1D() = default;
  // f >= 0 on n equal bins of [0,1). An all-zero f becomes uniform (so sampling stays defined);
  // integral() still reports 0 so callers can tell.
  explicit PiecewiseConstant1D(std::span<const double> f);

  struct Sample {
    double x = 0.0;    // in [0, 1)
    double pdf = 0.0;  // density with respect to x
    size_t bin = 0;
  };
  // Inverts the CDF; u in [0,1).
  Sample sample(double u) const;
  double pdf(double x) const;
  // Probability of bin i (the discrete distribution, for choosing one of n items).
  double binProbability(size_t i) const { return (cdf_[i + 1] - cdf_[i]); }
  size_t size() const { return func_.size(); }
  double integral() const { return integral_; }

 private:
  std::vector<double> func_;
  std::vector<double> cdf_;  // size n + 1, cdf_[0] = 0, cdf_[n] = 1
  double integral_ = 0.0;
};

class PiecewiseConstant2D {
 public:
  PiecewiseConstant2D() = default;
  // f is row-major, nv rows of nu values: f[v * nu + u].
  PiecewiseConstant2D(std::span<const double> f, size_t nu, size_t nv);

  struct Sample {
    Vec2 uv{0.0};
    double pdf = 0.0;  // density with respect to (u, v) on [0,1)^2
  };
  Sample sample(const Vec2& u) const;
  double pdf(const Vec2& uv) const;
  double integral() const { return marginal_.integral(); }

 private:
  std::vector<PiecewiseConstant1D> conditional_;  // one per row v
  PiecewiseConstant1D marginal_;                  // over rows
};

}  // namespace glow
