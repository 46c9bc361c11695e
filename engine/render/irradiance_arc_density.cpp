#include "render/irradiance_arc_density.h"

#include <algorithm>
#include <cmath>

namespace glow {

double IrradianceArcDensity::ChordLine::antiderivative(double sigma) const {
  return (alpha * sigma / heSq - beta) / std::sqrt(heSq + sigma * sigma);
}

double IrradianceArcDensity::ChordLine::density(double sigma) const {
  if (!(sigma >= sigma0 && sigma <= sigma1)) return 0.0;
  const double r2 = heSq + sigma * sigma;
  return std::max(0.0, alpha + beta * sigma) / (r2 * std::sqrt(r2) * (g1 - g0));
}

double IrradianceArcDensity::ChordLine::invert(double u) const {
  // sigma = h_e tan theta turns G into A sin(theta - phi) / h_e^2, A = |(alpha, beta h_e)|; the
  // lit part is where cos(theta - phi) > 0, asin's own branch.
  const double he = std::sqrt(heSq);
  const double amplitude = std::hypot(alpha, beta * he);
  const double target = g0 + u * (g1 - g0);
  const double theta = std::atan2(beta * he, alpha) + std::asin(std::clamp(heSq * target / amplitude, -1.0, 1.0));
  return std::clamp(he * std::tan(theta), sigma0, sigma1);
}

IrradianceArcDensity::IrradianceArcDensity(const GlowStrand& g, const Receiver& receiver) : strand_(g) {
  for (int k = 0; k < kSegments; ++k) {
    cdf_[k + 1] = cdf_[k];
    const CurveSegment& segment = g.curve.segment(k);
    const double chord = segment.chord;
    const double arc = g.segmentArcLength[k + 1] - g.segmentArcLength[k];
    if (!(chord > 0.0) || !(arc > 0.0) || !(g.segmentPower[k] > 0.0)) continue;
    const Vec3& T = segment.direction;
    const double footTau = glm::dot(receiver.position - segment.a, T);  // tau of the foot of p
    const Vec3 toFoot = segment.a + footTau * T - receiver.position;
    ChordLine& line = lines_[k];
    line.heSq = glm::dot(toFoot, toFoot) + g.segmentWidthSq[k];
    if (!(line.heSq > 0.0)) continue;
    line.alpha = glm::dot(receiver.normal, toFoot);
    line.beta = glm::dot(receiver.normal, T);
    line.sigma0 = -footTau;
    line.sigma1 = chord - footTau;
    // The lit part: alpha + beta sigma > 0.
    if (line.beta > 0.0) line.sigma0 = std::max(line.sigma0, -line.alpha / line.beta);
    else if (line.beta < 0.0) line.sigma1 = std::min(line.sigma1, -line.alpha / line.beta);
    else if (!(line.alpha > 0.0)) continue;
    if (!(line.sigma1 > line.sigma0)) continue;
    line.g0 = line.antiderivative(line.sigma0);
    line.g1 = line.antiderivative(line.sigma1);
    const double weight = g.segmentPower[k] / chord * (line.g1 - line.g0);
    if (!(weight > 0.0) || !std::isfinite(weight)) continue;
    line.s0 = g.segmentArcLength[k];
    line.sPerSigma = arc / chord;
    line.sigmaAtS0 = -footTau;
    cdf_[k + 1] += weight;
  }
  total_ = cdf_[kSegments];
  if (!std::isfinite(total_)) total_ = 0.0;
}

ArcLengthSample IrradianceArcDensity::sample(double u) const {
  const double v = u * total_;
  int k = 0;
  while (k < kSegments - 1 && !(v < cdf_[k + 1])) ++k;
  while (k > 0 && !(cdf_[k + 1] > cdf_[k])) --k;  // u rounded past the last lit segment
  const double weight = cdf_[k + 1] - cdf_[k];
  const ChordLine& line = lines_[k];
  const double sigma = line.invert(std::clamp((v - cdf_[k]) / weight, 0.0, 1.0));
  const double s = std::clamp(line.s0 + (sigma - line.sigmaAtS0) * line.sPerSigma, strand_.segmentArcLength[k],
                              strand_.segmentArcLength[k + 1]);
  return {s, pdf(s)};
}

double IrradianceArcDensity::pdf(double s) const {
  for (int k = 0; k < kSegments; ++k) {
    if (!(s >= strand_.segmentArcLength[k] && s <= strand_.segmentArcLength[k + 1])) continue;
    const double weight = cdf_[k + 1] - cdf_[k];
    if (!(weight > 0.0)) return 0.0;
    const ChordLine& line = lines_[k];
    return weight / total_ * line.density(line.sigmaAtS0 + (s - line.s0) / line.sPerSigma) / line.sPerSigma;
  }
  return 0.0;
}

}  // namespace glow
