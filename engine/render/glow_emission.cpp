#include "render/glow_emission.h"

#include <algorithm>
#include <cmath>

namespace glow {

namespace {

// Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017.
void orthonormalBasis(const Vec3& n, Vec3* b1, Vec3* b2) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  *b1 = Vec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  *b2 = Vec3(b, sign + n.y * n.y * a, -n.y);
}

}  // namespace

GlowEmissionSampler::GlowEmissionSampler(const GlowField& field) : field_(&field) {
  strandCdf_.resize(field.strandCount());
  double sum = 0.0;
  for (size_t i = 0; i < field.strandCount(); ++i) strandCdf_[i] = sum += field.strand(i).power();
}

double GlowEmissionSampler::selectionProbability(size_t strand) const {
  const double total = strandCdf_.empty() ? 0.0 : strandCdf_.back();
  return total > 0.0 ? field_->strand(strand).power() / total : 0.0;
}

namespace {

// The receiver's own density for strand g, where it is worth aiming: where the receiver is nearer
// the strand's bounds than the strand's length (farther, 1/d^2 changes along it by under
// (1 + L/d)^2 = 4x, drawing by power is about as good and the eight chords are not worth their
// cost) and some segment lights it.
std::optional<IrradianceArcDensity> aimedDensity(const GlowStrand& g, const std::optional<Receiver>& receiver) {
  if (!receiver || !(g.bounds.distance(receiver->position) < g.curve.length())) return std::nullopt;
  IrradianceArcDensity toward(g, *receiver);
  if (!toward.usable()) return std::nullopt;
  return toward;
}

}  // namespace

double GlowEmissionSampler::mixturePdf(double powerPdf, double towardPdf) {
  return kPowerShare * powerPdf + (1.0 - kPowerShare) * towardPdf;
}

ArcLengthSample GlowEmissionSampler::sampleArc(const GlowStrand& g, double u,
                                               const std::optional<Receiver>& receiver) const {
  const std::optional<IrradianceArcDensity> toward = aimedDensity(g, receiver);
  if (!toward) return g.table.samplePower(u);
  // One number for both: its first kPowerShare picks the power density, the rest the other (whose
  // sample brings its own density, so each part is evaluated once).
  if (u < kPowerShare) {
    const double s = g.table.samplePower(u / kPowerShare).s;
    return {s, mixturePdf(g.table.powerPdf(s), toward->pdf(s))};
  }
  const ArcLengthSample a = toward->sample((u - kPowerShare) / (1.0 - kPowerShare));
  return {a.s, mixturePdf(g.table.powerPdf(a.s), a.pdf)};
}

double GlowEmissionSampler::arcPdf(const GlowStrand& g, double s, const std::optional<Receiver>& receiver) const {
  const std::optional<IrradianceArcDensity> toward = aimedDensity(g, receiver);
  return toward ? mixturePdf(g.table.powerPdf(s), toward->pdf(s)) : g.table.powerPdf(s);
}

EmissionSample GlowEmissionSampler::sample(double uStrand, double uArc, const Vec2& uDisc,
                                           const std::optional<Receiver>& receiver) const {
  EmissionSample out;
  const double total = strandCdf_.empty() ? 0.0 : strandCdf_.back();
  if (!(total > 0.0)) return out;
  const auto it = std::upper_bound(strandCdf_.begin(), strandCdf_.end(), uStrand * total);
  out.strand = std::min<size_t>(strandCdf_.size() - 1, static_cast<size_t>(it - strandCdf_.begin()));
  const GlowStrand& g = field_->strand(out.strand);
  const StrandCoefficients& c = g.solver.coefficients();
  const ArcLengthSample arc = sampleArc(g, uArc, receiver);
  const double t = g.curve.parameterAt(arc.s);
  const double widthSq = g.table.widthSqAt(arc.s);
  // Truncated 2D Gaussian exp(-r^2/w^2) / (pi w^2) on r <= R: r^2 = -w^2 ln(1 - u (1 - tau)).
  const double keep = 1.0 - c.cutoff;
  out.s = arc.s;
  out.r = std::sqrt(-widthSq * std::log1p(-uDisc.x * keep));
  const double phi = 2.0 * kPi * uDisc.y;
  Vec3 b1, b2;
  orthonormalBasis(g.curve.unitTangent(t), &b1, &b2);
  const Vec3 offset = out.r * (std::cos(phi) * b1 + std::sin(phi) * b2);
  out.position = g.curve.position(t) + offset;
  // (s, r, phi) -> x has Jacobian 1 - offset . dT/ds (the tube is thicker on the outer side).
  const double jacobian = std::max(1e-6, 1.0 - glm::dot(offset, g.curve.curvatureVector(t)));
  const double disc = std::exp(-out.r * out.r / widthSq) / (kPi * widthSq * keep);
  out.pdf = selectionProbability(out.strand) * arc.pdf * disc / jacobian;
  return out;
}

Vec3 GlowEmissionSampler::emissionOf(const EmissionSample& point) const {
  // The point's closest curve point is B(t) (the offset is normal to the tangent and shorter than
  // the radius of curvature), so its emission needs no closest-point search: the pdf already
  // makes that assumption, and strandEmission(point.position) agrees (tests/discharge/glow_field_test.cpp).
  return field_->profile(point.strand, point.s).emissionAt(point.r) * field_->strand(point.strand).colour;
}

double GlowEmissionSampler::pdfAt(size_t strand, const CurvePoint& p, const Vec3& x,
                                  const std::optional<Receiver>& receiver) const {
  const GlowStrand& g = field_->strand(strand);
  if (!(g.power() > 0.0)) return 0.0;
  const StrandCoefficients& c = g.solver.coefficients();
  const double widthSq = g.table.widthSqAt(p.s);
  if (p.distance * p.distance > widthSq * std::log(1.0 / c.cutoff)) return 0.0;
  const Vec3 offset = x - p.position;
  const double jacobian = std::max(1e-6, 1.0 - glm::dot(offset, g.curve.curvatureVector(p.t)));
  const double disc = std::exp(-p.distance * p.distance / widthSq) / (kPi * widthSq * (1.0 - c.cutoff));
  return selectionProbability(strand) * arcPdf(g, p.s, receiver) * disc / jacobian;
}

double GlowEmissionSampler::strandPdf(size_t strand, const Vec3& x, const std::optional<Receiver>& receiver) const {
  if (!(field_->strand(strand).power() > 0.0)) return 0.0;
  const std::optional<CurvePoint> p = field_->tubePoint(strand, x);
  return p ? pdfAt(strand, *p, x, receiver) : 0.0;
}

GlowEmissionSampler::EmissionAndPdf GlowEmissionSampler::strandEmissionAndPdf(
    size_t strand, const Vec3& x, const std::optional<Receiver>& receiver) const {
  const std::optional<CurvePoint> p = field_->tubePoint(strand, x);
  if (!p) return {};
  return {field_->emissionAt(strand, *p), pdfAt(strand, *p, x, receiver)};
}

}  // namespace glow
