#include "discharge/glow_field.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/memory_budget.h"
#include "discharge/accurate_solve.h"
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

void buildGeometry(GlowStrand& g, const CubicBezier& curve) {
  g.curve = StrandCurve(curve);
  for (int i = 0; i <= GlowStrand::kBoundSegments; ++i)
    g.segmentArcLength[i] = g.curve.arcLength(static_cast<double>(i) / GlowStrand::kBoundSegments);
}

// A ray's emission across segment i is the line sampler's Gaussian itself (MODEL.md section 2:
// alpha Gamma exp(-r^2 / w^2) / (pi w^2) along a straight line is a Gaussian in the ray's t) when
// the segment is straight against the channel's width and its width and power per unit length
// barely change along it; elsewhere the sampler keeps its defensive mixture (truncated_normal.h).
constexpr double kStraightAgainstWidth = 0.01;  // the sub-curve's distance from its chord / w
constexpr double kProfileChange = 0.02;         // largest relative change of w and of alpha Gamma
bool crossingProfileIsGaussian(const GlowStrand& g, int i) {
  const double sa = g.segmentArcLength[i], sb = g.segmentArcLength[i + 1];
  const StrandCoefficients& c = g.solver.coefficients();
  double wLo = kInfinity, wHi = 0.0, dLo = kInfinity, dHi = 0.0;
  for (double s : {sa, 0.5 * (sa + sb), sb}) {
    const StrandState y = g.table.at(s);
    const double w = std::sqrt(y.widthSq), density = c.ionization(s) * y.gamma;
    wLo = std::min(wLo, w), wHi = std::max(wHi, w);
    dLo = std::min(dLo, density), dHi = std::max(dHi, density);
  }
  return g.curve.segment(i).deviation <= kStraightAgainstWidth * wLo && wHi <= (1.0 + kProfileChange) * wLo &&
         dHi <= (1.0 + kProfileChange) * dLo && dLo > 0.0;
}

// Whether nothing of strand g emits past `plane` (GlowStrand::EndPlane): a segment's glow lies
// within its capsule, so only the segments whose capsule reaches past the plane could light
// something there, and a straight one along the end's tangent lights nothing past it (the
// closest point of its points there is the end).
constexpr double kAlongTangent = 1e-4;  // 1 - cos of the largest angle between chord and tangent
bool planeBoundsGlow(const GlowStrand& g, const GlowStrand::EndPlane& plane) {
  for (int i = 0; i < GlowStrand::kBoundSegments; ++i) {
    const CurveSegment& segment = g.curve.segment(i);
    const double reach = g.segmentRadius[i] + segment.deviation;
    const double depth = -std::max(glm::dot(segment.a - plane.point, plane.outward),
                                   glm::dot(segment.b - plane.point, plane.outward));
    if (depth >= reach) continue;  // the capsule stays in front of the plane
    const double chord = glm::length(segment.b - segment.a);
    if (!g.segmentProfileKnown[i] || !(chord > 0.0) ||
        std::abs(glm::dot(segment.b - segment.a, plane.outward)) < (1.0 - kAlongTangent) * chord)
      return false;
  }
  return true;
}

void buildEndPlanes(GlowStrand& g) {
  g.endPlanes = {GlowStrand::EndPlane{g.curve.position(0.0), -g.curve.unitTangent(0.0)},
                 GlowStrand::EndPlane{g.curve.position(1.0), g.curve.unitTangent(1.0)}};
  for (GlowStrand::EndPlane& plane : g.endPlanes) plane.boundsGlow = planeBoundsGlow(g, plane);
}

void solvePhysics(GlowStrand& g, const DischargeSettings& settings, const GasLibrary& gases) {
  const Gas& gas = gases.find(settings.gas);
  g.colour = emissionColour(settings, gas.colour);
  g.bounds = Bounds3{};
  g.segmentProfileKnown = {};
  g.endPlanes = {};
  g.segmentPower = {};
  g.segmentWidthSq = {};
  const double length = g.curve.length();
  if (!(length > kMinLength)) {
    g.table = StrandTable();
    g.diagnostics = StrandDiagnostics{};
    return;
  }
  const StrandCoefficients coefficients = resolveCoefficients(settings, gas, length);
  StrandSolution solution;
  if (settings.solver.accuracy > 0.0) {  // the solver chooses (accurate_solve.h)
    AccurateSolve chosen = solveToAccuracy(coefficients, settings.solver);
    g.solver = chosen.solver;
    solution = std::move(chosen.solution);
  } else {
    g.solver = StrandSolver(coefficients, settings.solver);
    solution = g.solver.solve();
  }
  g.table = std::move(solution.table);
  g.diagnostics = solution.diagnostics;
  // R(s) is non-decreasing (D >= 0), so a segment's largest radius is at its far end.
  const double factor = g.solver.coefficients().activeRadiusFactor() * kBoundsPadding;
  for (int i = 0; i < GlowStrand::kBoundSegments; ++i) {
    g.segmentRadius[i] = factor * std::sqrt(g.table.widthSqBound(g.segmentArcLength[i + 1]));
    g.segmentWidthSq[i] = g.table.widthSqAt(0.5 * (g.segmentArcLength[i] + g.segmentArcLength[i + 1]));
    g.segmentPower[i] = g.table.totalPower() * std::max(0.0, g.table.powerCdf(g.segmentArcLength[i + 1]) -
                                                                 g.table.powerCdf(g.segmentArcLength[i]));
    g.bounds.extend(g.segmentBounds(i));
    g.segmentProfileKnown[i] = crossingProfileIsGaussian(g, i);
  }
  buildEndPlanes(g);
}

}  // namespace

double StrandSample::emissionAt(double r) const {
  if (!(r <= activeRadius) || !(widthSq > 0.0)) return 0.0;
  return powerDensity * std::exp(-r * r / widthSq) / (kPi * widthSq);
}

uint64_t GlowField::memoryFor(uint64_t strands, uint64_t tableNodes) {
  // Per strand: its geometry and solver, its box in the BVH (two, while it is built) and CDF
  // entry, and its input; per node: the node, the table's contiguous copies of its s and Q and its
  // interval's first-knot index (strand_table.h; an int32, counted as a double).
  constexpr uint64_t kPerStrand =
      sizeof(GlowStrand) + 3 * sizeof(Bounds3) + sizeof(double) + sizeof(GlowStrandInput) + 2 * sizeof(DischargeSettings);
  constexpr uint64_t kPerNode = sizeof(StrandNode) + 3 * sizeof(double);
  return addBytes(bytesFor(strands, kPerStrand), bytesFor(tableNodes, kPerNode));
}

void GlowField::requireMemoryFor(uint64_t strands, uint64_t tableNodes, int64_t maxSteps) {
  requireMemory(memoryFor(strands, tableNodes),
                "solving " + std::to_string(strands) + " strands with up to " + std::to_string(maxSteps + 1) +
                    " table nodes each (discharge.solver.steps = " + std::to_string(maxSteps) + ")");
}

GlowField::GlowField(std::span<const GlowStrandInput> strands, const GasLibrary& gases) {
  requireMemoryFor(strands, [](const GlowStrandInput& s) -> const DischargeSettings& { return s.settings; });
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
  requireMemoryFor(settings, [](const DischargeSettings& s) -> const DischargeSettings& { return s; });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, strands_.size(), 16),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t i = range.begin(); i != range.end(); ++i)
                        solvePhysics(strands_[i], settings[i], gases);
                    });
  bounds_ = Bounds3{};
  totalPower_ = 0.0;
  for (const GlowStrand& g : strands_) {
    totalPower_ += g.power();
    bounds_.extend(g.bounds);
  }
}

CurvePoint GlowField::closestPoint(size_t strand, const Vec3& x) const {
  return strands_[strand].curve.closestPoint(x);
}

namespace {

// Point-wise (the paper's) integrates from the root per lookup, except where an accuracy target
// is set and the table's own estimate meets it: there the cache answers.
bool integratesPerLookup(const GlowStrand& g) {
  const SolverSettings& solver = g.solver.settings();
  const bool tableMeetsAccuracy = solver.accuracy > 0.0 && !g.diagnostics.inaccurate;
  return solver.mode == EvaluationMode::PointWise && !tableMeetsAccuracy;
}

}  // namespace

StrandSample GlowField::profile(size_t strand, double s) const {
  const GlowStrand& g = strands_[strand];
  if (g.degenerate()) return {};
  const StrandCoefficients& c = g.solver.coefficients();
  const StrandState y = integratesPerLookup(g) ? g.solver.integrateTo(s) : g.table.at(s);
  StrandSample out;
  out.gamma = y.gamma;
  out.widthSq = y.widthSq;
  out.power = y.power;
  out.alpha = c.ionization(s);
  out.powerDensity = c.intensityScale * out.alpha * y.gamma;
  out.activeRadius = std::sqrt(y.widthSq) * c.activeRadiusFactor();
  return out;
}

double GlowField::activeRadius(size_t strand, double s) const {
  const GlowStrand& g = strands_[strand];
  if (g.degenerate()) return 0.0;
  const double widthSq = integratesPerLookup(g) ? g.solver.integrateTo(s).widthSq : g.table.widthSqAt(s);
  return std::sqrt(widthSq) * g.solver.coefficients().activeRadiusFactor();
}

std::optional<CurvePoint> GlowField::tubePoint(size_t strand, const Vec3& x) const {
  const GlowStrand& g = strands_[strand];
  if (!g.bounds.contains(x)) return std::nullopt;
  const CurvePoint p = g.curve.closestPoint(x);
  // A closest point at an end with x past that end's plane is outside.
  const double tolerance = 1e-9 * (p.distance + g.curve.length());
  if (p.t <= 0.0 && glm::dot(x - p.position, g.curve.unitTangent(0.0)) < -tolerance) return std::nullopt;
  if (p.t >= 1.0 && glm::dot(x - p.position, g.curve.unitTangent(1.0)) > tolerance) return std::nullopt;
  return p;
}

Vec3 GlowField::emissionAt(size_t strand, const CurvePoint& p) const {
  return profile(strand, p.s).emissionAt(p.distance) * strands_[strand].colour;
}

Vec3 GlowField::strandEmission(size_t strand, const Vec3& x) const {
  const std::optional<CurvePoint> p = tubePoint(strand, x);
  return p ? emissionAt(strand, *p) : Vec3(0.0);
}

double GlowField::activeRegionDistance(size_t strand, const Vec3& x) const {
  const GlowStrand& g = strands_[strand];
  const double boxDistance = g.bounds.distance(x);
  if (g.degenerate() || boxDistance == kInfinity) return kInfinity;
  // For s in segment i, |x - B(s)| >= max(r*, the segment's distance bound) and R(s) <= radius_i,
  // so min_i of their difference bounds min_s |x - B(s)| - R(s), the distance to the union of the
  // balls B(B(s), R(s)) that contains the active region.
  const double closest = g.curve.closestPoint(x).distance;
  double bound = kInfinity;
  for (int i = 0; i < GlowStrand::kBoundSegments; ++i)
    bound = std::min(bound, std::max(closest, g.curve.segment(i).distanceBound(x)) - g.segmentRadius[i]);
  return std::max(bound, boxDistance);
}

StrandDiagnostics GlowField::diagnostics() const {
  StrandDiagnostics all;
  for (const GlowStrand& g : strands_) all.merge(g.diagnostics);
  return all;
}

}  // namespace glow
