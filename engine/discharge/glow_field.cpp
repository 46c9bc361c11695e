#include "discharge/glow_field.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "discharge/coefficients.h"

namespace glow {

namespace {

// Strands shorter than this are skipped (no emission, empty bounds): zero-length curves come
// from degenerate input and have no tangent.
constexpr double kMinLength = 1e-12;
// Point-wise lookups run their own march, which may land a hair off the table between nodes,
// and a segment ending exactly on a node may read that node's w^2 off by rounding: the bounds
// leave this much room.
constexpr double kBoundsPadding = 1.001;

// Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017.
void orthonormalBasis(const Vec3& n, Vec3* b1, Vec3* b2) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  *b1 = Vec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  *b2 = Vec3(b, sign + n.y * n.y * a, -n.y);
}

void buildGeometry(GlowStrand& g, const CubicBezier& curve) {
  g.curve = StrandCurve(curve);
  for (int i = 0; i <= GlowStrand::kBoundSegments; ++i)
    g.segmentArcLength[i] = g.curve.arcLength(static_cast<double>(i) / GlowStrand::kBoundSegments);
}

void solvePhysics(GlowStrand& g, const DischargeSettings& settings, const GasLibrary& gases) {
  const Gas& gas = gases.find(settings.gas);
  g.colour = gas.colour;
  g.bounds = Bounds3{};
  const double length = g.curve.length();
  if (!(length > kMinLength)) {
    g.table = StrandTable();
    g.diagnostics = StrandDiagnostics{};
    return;
  }
  g.solver = StrandSolver(resolveCoefficients(settings, gas, length), settings.solver);
  StrandSolution solution = g.solver.solve();
  g.table = std::move(solution.table);
  g.diagnostics = solution.diagnostics;
  // R(s) is non-decreasing (D >= 0), so a segment's largest radius is at its far end.
  const double factor = g.solver.coefficients().activeRadiusFactor() * kBoundsPadding;
  for (int i = 0; i < GlowStrand::kBoundSegments; ++i) {
    g.segmentRadius[i] = factor * std::sqrt(g.table.widthSqBound(g.segmentArcLength[i + 1]));
    g.bounds.extend(g.segmentBounds(i));
  }
}

}  // namespace

double StrandSample::emissionAt(double r) const {
  if (!(r <= activeRadius) || !(widthSq > 0.0)) return 0.0;
  return powerDensity * std::exp(-r * r / widthSq) / (kPi * widthSq);
}

GlowField::GlowField(std::span<const GlowStrandInput> strands, const GasLibrary& gases) {
  strands_.resize(strands.size());
  std::vector<DischargeSettings> settings(strands.size());
  for (size_t i = 0; i < strands.size(); ++i) {
    buildGeometry(strands_[i], strands[i].curve);
    settings[i] = strands[i].settings;
  }
  resolve(settings, gases);
}

void GlowField::resolve(std::span<const DischargeSettings> settings, const GasLibrary& gases) {
  if (settings.size() != strands_.size())
    throw GlowError("GlowField::resolve: " + std::to_string(settings.size()) +
                    " settings for " + std::to_string(strands_.size()) + " strands");
  for (const DischargeSettings& s : settings) gases.find(s.gas);  // fail before touching anything
  tbb::parallel_for(tbb::blocked_range<size_t>(0, strands_.size(), 16),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t i = range.begin(); i != range.end(); ++i)
                        solvePhysics(strands_[i], settings[i], gases);
                    });
  strandCdf_.resize(strands_.size());
  bounds_ = Bounds3{};
  std::vector<Bounds3> boxes(strands_.size());
  double sum = 0.0;
  for (size_t i = 0; i < strands_.size(); ++i) {
    sum += strands_[i].power();
    strandCdf_[i] = sum;
    boxes[i] = strands_[i].bounds;
    bounds_.extend(boxes[i]);
  }
  // The curves are those of the last build unless this is the first solve: refit the tree.
  if (bvh_.itemCount() == boxes.size() && !boxes.empty()) {
    bvh_.refit(boxes);
  } else {
    bvh_.build(boxes);
  }
}

CurvePoint GlowField::closestPoint(size_t strand, const Vec3& x) const {
  return strands_[strand].curve.closestPoint(x);
}

StrandSample GlowField::profile(size_t strand, double s) const {
  const GlowStrand& g = strands_[strand];
  if (g.degenerate()) return {};
  const StrandCoefficients& c = g.solver.coefficients();
  const StrandState y = g.solver.settings().mode == EvaluationMode::PointWise
                            ? g.solver.integrateTo(s)
                            : g.table.at(s);
  StrandSample out;
  out.gamma = y.gamma;
  out.widthSq = y.widthSq;
  out.power = y.power;
  out.alpha = c.ionization(s);
  out.powerDensity = c.intensityScale * out.alpha * y.gamma;
  out.activeRadius = std::sqrt(y.widthSq) * c.activeRadiusFactor();
  return out;
}

// The glow is the tube around the curve between its end planes: a closest point at an end
// with x past that end's plane is outside (rounded caps would be light the sampler never
// proposes).
bool GlowField::beyondEnds(const GlowStrand& g, const CurvePoint& p, const Vec3& x) const {
  const double tolerance = 1e-9 * (p.distance + g.curve.length());
  if (p.t <= 0.0) return glm::dot(x - p.position, g.curve.unitTangent(0.0)) < -tolerance;
  if (p.t >= 1.0) return glm::dot(x - p.position, g.curve.unitTangent(1.0)) > tolerance;
  return false;
}

Vec3 GlowField::emissionAt(size_t strand, const CurvePoint& p) const {
  return profile(strand, p.s).emissionAt(p.distance) * strands_[strand].colour;
}

Vec3 GlowField::strandEmission(size_t strand, const Vec3& x) const {
  const GlowStrand& g = strands_[strand];
  if (!g.bounds.contains(x)) return Vec3(0.0);
  const CurvePoint p = g.curve.closestPoint(x);
  if (beyondEnds(g, p, x)) return Vec3(0.0);
  return emissionAt(strand, p);
}

GlowField::EmissionAndPdf GlowField::strandEmissionAndPdf(size_t strand, const Vec3& x) const {
  const GlowStrand& g = strands_[strand];
  if (!g.bounds.contains(x)) return {};
  const CurvePoint p = g.curve.closestPoint(x);
  if (beyondEnds(g, p, x)) return {};
  return {emissionAt(strand, p), pdfAt(strand, p, x)};
}

StrandDiagnostics GlowField::diagnostics() const {
  StrandDiagnostics all;
  for (const GlowStrand& g : strands_) all.merge(g.diagnostics);
  return all;
}

Vec3 GlowField::emission(const Vec3& x) const {
  Vec3 sum(0.0);
  bvh_.forEachContaining(x, [&](uint32_t i) { sum += strandEmission(i, x); });
  return sum;
}

double GlowField::activeRegionDistance(size_t strand, const Vec3& x) const {
  const GlowStrand& g = strands_[strand];
  const double boxDistance = g.bounds.distance(x);
  if (g.degenerate() || boxDistance == kInfinity) return kInfinity;
  // For s in segment i, |x - B(s)| >= max(r*, the segment's distance bound) and
  // R(s) <= radius_i, so min_i of their difference bounds min_s |x - B(s)| - R(s), the distance
  // to the union of the balls B(B(s), R(s)) that contains the active region.
  const double closest = g.curve.closestPoint(x).distance;
  double bound = kInfinity;
  for (int i = 0; i < GlowStrand::kBoundSegments; ++i)
    bound = std::min(bound, std::max(closest, g.curve.segment(i).distanceBound(x)) - g.segmentRadius[i]);
  return std::max(bound, boxDistance);
}

double GlowField::activeRegionDistance(const Vec3& x) const {
  return bvh_.nearest(x, [&](uint32_t i) { return activeRegionDistance(i, x); });
}

double GlowField::strandSelectionProbability(size_t strand) const {
  const double total = totalPower();
  return total > 0.0 ? strands_[strand].power() / total : 0.0;
}

EmissionSample GlowField::sampleEmission(double uStrand, double uArc, const Vec2& uDisc) const {
  EmissionSample out;
  const double total = totalPower();
  if (!(total > 0.0)) return out;
  const auto it = std::upper_bound(strandCdf_.begin(), strandCdf_.end(), uStrand * total);
  out.strand = std::min<size_t>(strands_.size() - 1, static_cast<size_t>(it - strandCdf_.begin()));
  const GlowStrand& g = strands_[out.strand];
  const StrandCoefficients& c = g.solver.coefficients();
  const ArcLengthSample arc = g.table.samplePower(uArc);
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
  out.pdf = strandSelectionProbability(out.strand) * arc.pdf * disc / jacobian;
  // The point's closest curve point is B(t) (the offset is normal to the tangent and shorter than
  // the radius of curvature), so its emission needs no closest-point search: the pdf above
  // already makes that assumption, and strandEmission(out.position) agrees (glow_field_test).
  out.emission = profile(out.strand, arc.s).emissionAt(out.r) * g.colour;
  return out;
}

double GlowField::pdfAt(size_t strand, const CurvePoint& p, const Vec3& x) const {
  const GlowStrand& g = strands_[strand];
  if (!(g.power() > 0.0)) return 0.0;
  const StrandCoefficients& c = g.solver.coefficients();
  const double widthSq = g.table.widthSqAt(p.s);
  if (p.distance * p.distance > widthSq * std::log(1.0 / c.cutoff)) return 0.0;
  const Vec3 offset = x - p.position;
  const double jacobian = std::max(1e-6, 1.0 - glm::dot(offset, g.curve.curvatureVector(p.t)));
  const double disc = std::exp(-p.distance * p.distance / widthSq) / (kPi * widthSq * (1.0 - c.cutoff));
  return strandSelectionProbability(strand) * g.table.powerPdf(p.s) * disc / jacobian;
}

double GlowField::strandPdf(size_t strand, const Vec3& x) const {
  const GlowStrand& g = strands_[strand];
  if (!g.bounds.contains(x) || !(g.power() > 0.0)) return 0.0;
  const CurvePoint p = g.curve.closestPoint(x);
  if (beyondEnds(g, p, x)) return 0.0;
  return pdfAt(strand, p, x);
}

double GlowField::emissionPdf(const Vec3& x) const {
  double sum = 0.0;
  bvh_.forEachContaining(x, [&](uint32_t i) { sum += strandPdf(i, x); });
  return sum;
}

}  // namespace glow
