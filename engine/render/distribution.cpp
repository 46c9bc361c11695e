#include "render/distribution.h"

#include <algorithm>

namespace glow {

PiecewiseConstant1D::PiecewiseConstant1D(std::span<const double> f) : func_(f.begin(), f.end()) {
  const size_t n = func_.size();
  cdf_.assign(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const double v = std::isfinite(func_[i]) ? std::max(func_[i], 0.0) : 0.0;
    func_[i] = v;
    cdf_[i + 1] = cdf_[i] + v / static_cast<double>(n);
  }
  integral_ = cdf_[n];
  if (integral_ > 0.0) {
    for (size_t i = 1; i <= n; ++i) cdf_[i] /= integral_;
  } else {
    for (size_t i = 1; i <= n; ++i) cdf_[i] = static_cast<double>(i) / static_cast<double>(n);
  }
  cdf_[n] = 1.0;
}

PiecewiseConstant1D::Sample PiecewiseConstant1D::sample(double u) const {
  const size_t n = func_.size();
  // Largest i with cdf_[i] <= u, clamped to a valid bin.
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - cdf_.begin()) - 1));
  i = std::min(i, n - 1);
  // Zero-probability bins can only be returned at a boundary; step over them.
  while (i + 1 < n && cdf_[i + 1] == cdf_[i]) ++i;
  const double width = cdf_[i + 1] - cdf_[i];
  const double du = width > 0.0 ? (u - cdf_[i]) / width : 0.5;
  Sample s;
  s.bin = i;
  s.x = std::min((static_cast<double>(i) + std::clamp(du, 0.0, 1.0)) / static_cast<double>(n),
                 std::nextafter(1.0, 0.0));
  s.pdf = width * static_cast<double>(n);
  return s;
}

double PiecewiseConstant1D::pdf(double x) const {
  const size_t n = func_.size();
  const size_t i = std::min(static_cast<size_t>(std::max(x, 0.0) * static_cast<double>(n)), n - 1);
  return (cdf_[i + 1] - cdf_[i]) * static_cast<double>(n);
}

PiecewiseConstant2D::PiecewiseConstant2D(std::span<const double> f, size_t nu, size_t nv) {
  conditional_.reserve(nv);
  std::vector<double> rowIntegrals(nv);
  for (size_t v = 0; v < nv; ++v) {
    conditional_.emplace_back(f.subspan(v * nu, nu));
    rowIntegrals[v] = conditional_.back().integral();
  }
  marginal_ = PiecewiseConstant1D(rowIntegrals);
}

PiecewiseConstant2D::Sample PiecewiseConstant2D::sample(const Vec2& u) const {
  const PiecewiseConstant1D::Sample row = marginal_.sample(u.y);
  const PiecewiseConstant1D::Sample col = conditional_[row.bin].sample(u.x);
  return {Vec2(col.x, row.x), col.pdf * row.pdf};
}

double PiecewiseConstant2D::pdf(const Vec2& uv) const {
  const size_t nv = conditional_.size();
  const size_t v = std::min(static_cast<size_t>(std::max(uv.y, 0.0) * static_cast<double>(nv)), nv - 1);
  return marginal_.pdf(uv.y) * conditional_[v].pdf(uv.x);
}

}  // namespace glow
