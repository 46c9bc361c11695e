#include "discharge/growth_bound.h"

#include <algorithm>
#include <cmath>

#include "discharge/node_grid.h"
#include "discharge/phi_functions.h"

namespace glow {

namespace {

// ln(integral_0^h e^{m t} dt) = ln(h phi1(m h)), without overflow for large m h.
double lnGrowingIntegral(double m, double h) {
  if (!(h > 0.0)) return -kInfinity;
  const double x = m * h;
  if (x > 700.0) return std::log(h) + x - std::log(x) + std::log1p(-std::exp(-x));
  return std::log(h) + std::log(phi1(x));
}

double logAddExp(double a, double b) {
  if (a < b) std::swap(a, b);
  if (b == -kInfinity) return a;
  return a + std::log1p(std::exp(b - a));
}

}  // namespace

namespace {

// The least loss rate on [a, b]: eta + beta P_min (1/g)(a) / v0.
double minLoss(const StrandCoefficients& c, double a, double b) {
  return c.eta + c.beta * c.ionDensity * c.ionProfile.minFactor(a / c.length, b / c.length) *
                     c.inverseFieldProfile(a) / c.driftSpeed;
}

}  // namespace

GrowthBound::GrowthBound(const StrandCoefficients& c) : c_(c) {
  auto minLoss = [&](double a, double b) { return glow::minLoss(c, a, b); };
  // Cells of the initial grid, halved (depth first, so the starts stay in order) while alpha
  // falls by more than half across one and still exceeds the losses at its start.
  const NodeGrid grid(c.length, c.falloffLength, kCells);
  std::vector<std::pair<double, double>> pending;
  for (int i = kCells - 1; i >= 0; --i) pending.push_back({grid.position(i), grid.position(i + 1)});
  while (!pending.empty()) {
    const auto [a, b] = pending.back();
    pending.pop_back();
    const double alphaA = c.ionization(a), alphaB = c.ionization(b), loss = minLoss(a, b);
    const bool loose = alphaA > 2.0 * alphaB && alphaA > loss;
    if (loose && start_.size() + pending.size() + 2 <= kMaxCells && b - a > 1e-12 * b) {
      const double m = 0.5 * (a + b);
      pending.push_back({m, b});
      pending.push_back({a, m});
      continue;
    }
    start_.push_back(a);
    maxRate_.push_back(alphaA - loss);
  }
  start_.push_back(c.length);
  const size_t n = maxRate_.size();
  fromCell_.assign(n + 1, 0.0);
  lnIntegral_.assign(n + 1, -kInfinity);
  // Backwards: the best growth from the start of cell i is to stop at once (0) or to cross the
  // cell at its bound and go on from the next.
  for (size_t i = n; i-- > 0;) {
    const double h = start_[i + 1] - start_[i];
    fromCell_[i] = std::max(0.0, maxRate_[i] * h + fromCell_[i + 1]);
    lnIntegral_[i] = logAddExp(lnGrowingIntegral(maxRate_[i], h), maxRate_[i] * h + lnIntegral_[i + 1]);
  }
}

size_t GrowthBound::cellOf(double s) const {
  const auto it = std::upper_bound(start_.begin(), start_.end() - 1, s);
  return static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - start_.begin()) - 1));
}

double GrowthBound::rateFrom(double s, size_t cell) const {
  return std::min(maxRate_[cell], c_.ionization(s) - minLoss(c_, s, start_[cell + 1]));
}

double GrowthBound::at(double s) const {
  const size_t i = cellOf(s);
  const double rest = std::max(0.0, start_[i + 1] - s);
  return std::max(0.0, rateFrom(s, i) * rest + fromCell_[i + 1]);
}

double GrowthBound::lnIntegralFrom(double s) const {
  const size_t i = cellOf(s);
  const double rest = std::max(0.0, start_[i + 1] - s), rate = rateFrom(s, i);
  return logAddExp(lnGrowingIntegral(rate, rest), rate * rest + lnIntegral_[i + 1]);
}

}  // namespace glow
