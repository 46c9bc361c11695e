#pragma once
// The line sampler's density on the part of a ray that one crossing owns (glow_line_sampler.h):
// the crossing's interval less the intervals of the same strand's lower-numbered segments, at
// most a few pieces. Its normal part is N(mu, sigma^2) truncated to those pieces, so where two
// capsules overlap (at every joint of a straight strand) each crossing puts its samples only
// where they count, and further to the ray's part in front of the strand's end planes where
// nothing emits past them (GlowStrand::EndPlane); its defensive part is uniform on the pieces
// (truncated_normal.h), so the density stays positive on all the crossing owns.
//   p(t) = f / |pieces| + (1 - f) [t in aim] phi((t - mu) / sigma) / (sigma M),
//   M = the normal's mass on the pieces' part in the aim.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/math.h"
#include "render/truncated_normal.h"

namespace glow {

struct LineInterval {
  double t0 = 0.0, t1 = 0.0;
  double length() const { return t1 - t0; }
};

class CrossingDensity {
 public:
  // Pieces beyond this many (a ray through a strand curled onto itself) are not split further:
  // the density then covers a little more than the crossing owns, whose samples count zero
  // (glow_light.cpp checks ownership), so it stays unbiased.
  static constexpr int kMaxPieces = 6;

  // `owned` starts as the crossing's interval; subtract() removes what lower segments own.
  explicit CrossingDensity(LineInterval interval) {
    if (interval.length() > 0.0) pieces_[count_++] = interval;
  }

  // Removes [a, b] from the pieces.
  void subtract(double a, double b) {
    std::array<LineInterval, kMaxPieces> kept;
    int n = 0;
    for (int i = 0; i < count_; ++i) {
      const LineInterval p = pieces_[i];
      const bool splits = a > p.t0 && b < p.t1;
      if (splits && n + 2 + (count_ - i - 1) > kMaxPieces) return;  // no room: keep the superset
      if (b <= p.t0 || a >= p.t1) {
        kept[n++] = p;
        continue;
      }
      if (a > p.t0) kept[n++] = {p.t0, a};
      if (b < p.t1) kept[n++] = {b, p.t1};
    }
    pieces_ = kept;
    count_ = n;
  }

  // Fixes the distribution once the pieces are final. The normal part is further truncated to
  // `aim` (in front of the end planes past which the strand emits nothing); the defensive part
  // covers all the pieces.
  void setDistribution(double mu, double sigma, double defensiveFraction,
                       LineInterval aim = {-kInfinity, kInfinity}) {
    mu_ = mu;
    sigma_ = sigma;
    defensive_ = defensiveFraction;
    aim_ = aim;
    length_ = 0.0;
    mass_ = 0.0;
    for (int i = 0; i < count_; ++i) {
      length_ += pieces_[i].length();
      const double a = std::max(pieces_[i].t0, aim.t0), b = std::min(pieces_[i].t1, aim.t1);
      normals_[i] = a < b ? TruncatedNormal(a, b, mu, sigma, 0.0) : TruncatedNormal();
      pieceMass_[i] = normals_[i].normalMass();
      mass_ += pieceMass_[i];
    }
    // Too far in the tail on every piece: the normal part degenerates to uniform.
    normalUsable_ = mass_ > 0.0 && std::isfinite(mass_);
  }

  bool empty() const { return count_ == 0; }  // every piece has a positive length
  int pieces() const { return count_; }
  const LineInterval& piece(int i) const { return pieces_[i]; }

  double sample(double u) const {
    if (!normalUsable_ || u < defensive_) return uniformSample(normalUsable_ ? u / defensive_ : u);
    double v = (u - defensive_) / (1.0 - defensive_) * mass_;
    int last = 0;
    for (int i = 0; i < count_; ++i) {
      if (!(pieceMass_[i] > 0.0)) continue;
      if (v < pieceMass_[i]) return normals_[i].sample(v / pieceMass_[i]);
      v -= pieceMass_[i];
      last = i;
    }
    return normals_[last].sample(1.0);  // v rounded past the last piece with mass
  }

  double pdf(double t) const {
    if (!contains(t)) return 0.0;
    if (!normalUsable_) return 1.0 / length_;
    if (!(t >= aim_.t0 && t <= aim_.t1)) return defensive_ / length_;
    const double z = (t - mu_) / sigma_;
    const double normal = std::exp(-0.5 * z * z) / (std::sqrt(2.0 * kPi) * sigma_ * mass_);
    return defensive_ / length_ + (1.0 - defensive_) * normal;
  }

 private:
  bool contains(double t) const {
    for (int i = 0; i < count_; ++i)
      if (t >= pieces_[i].t0 && t <= pieces_[i].t1) return true;
    return false;
  }
  // The point at fraction v of the pieces' total length.
  double uniformSample(double v) const {
    double d = v * length_;
    for (int i = 0; i < count_; ++i) {
      if (d <= pieces_[i].length() || i == count_ - 1) return std::clamp(pieces_[i].t0 + d, pieces_[i].t0, pieces_[i].t1);
      d -= pieces_[i].length();
    }
    return pieces_[0].t0;
  }

  std::array<LineInterval, kMaxPieces> pieces_{};
  std::array<TruncatedNormal, kMaxPieces> normals_{};
  std::array<double, kMaxPieces> pieceMass_{};
  int count_ = 0;
  LineInterval aim_{-kInfinity, kInfinity};
  double mu_ = 0.0, sigma_ = 1.0, defensive_ = TruncatedNormal::kDefensiveFraction;
  double length_ = 0.0, mass_ = 0.0;
  bool normalUsable_ = false;
};

}  // namespace glow
