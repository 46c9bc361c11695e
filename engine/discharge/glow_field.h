#pragma once
// The solved glow of a scene (DESIGN.md data flow: StrandSet -> GlowField -> Renderer): every
// strand's geometry, transport solution and colour, with the queries the renderer needs
// (MODEL.md sections 2-4): emission at a point, the closest point (s, r) on a strand, a
// lower bound of the distance to the active region for sphere tracing, the per-strand emission
// profile along s for a ray's line integral, and light sampling by emitted power.
#include <array>
#include <span>
#include <vector>

#include "core/error.h"
#include "discharge/bounds.h"
#include "discharge/discharge_settings.h"
#include "discharge/gas.h"
#include "discharge/strand_bvh.h"
#include "discharge/strand_curve.h"
#include "discharge/strand_solver.h"

namespace glow {

// What GlowField is built from: one curve per strand and its resolved settings (the scene's
// discharge section with the mesh's and the strand's overrides applied).
struct GlowStrandInput {
  CubicBezier curve;
  DischargeSettings settings;
};

// The state along a strand at arc length s, as the renderer integrates it.
struct StrandSample {
  double gamma = 0.0;         // Gamma(s) [1/s]
  double widthSq = 0.0;       // w(s)^2 [m^2]
  double alpha = 0.0;         // alpha(s) [1/m]
  double power = 0.0;         // Q(s), emitted power from the root to s
  double powerDensity = 0.0;  // c_x alpha Gamma: emitted power per unit length at s
  double activeRadius = 0.0;  // R(s) = w(s) sqrt(ln(1/tau))
  // Emission density (before colour) at distance r from the curve: the Gaussian cross-section
  // c_x alpha Gamma exp(-r^2 / w^2) / (pi w^2) inside R(s), zero outside.
  double emissionAt(double r) const;
};

// A point drawn by emitted power (MODEL.md section 4, next-event estimation). With `emission`
// the selected strand's emission at `position`, emission / pdf is an unbiased estimate of the
// glow's total emission integral (one strand per sample, chosen with probability P_i / P).
struct EmissionSample {
  Vec3 position{0.0};
  Vec3 emission{0.0};  // RGB emission of strand `strand` at `position` [W/m^3, renderer units]
  double pdf = 0.0;    // per unit volume, including the strand's selection probability
  size_t strand = 0;
  double s = 0.0;
  double r = 0.0;
};

// One solved strand.
struct GlowStrand {
  static constexpr int kBoundSegments = StrandCurve::kSegments;  // uniform in t

  StrandCurve curve;
  StrandSolver solver;  // its coefficients and settings; runs the point-wise lookups
  StrandTable table;
  StrandDiagnostics diagnostics;
  Vec3 colour{0.0};  // linear sRGB of the gas, max component 1
  // Conservative bounds: the hull of the curve over each t segment (curve.segment(i)), grown by
  // the largest active-region radius over it, and their union.
  std::array<double, kBoundSegments + 1> segmentArcLength{};
  std::array<double, kBoundSegments> segmentRadius{};
  Bounds3 bounds;

  bool degenerate() const { return table.nodes().empty(); }
  double power() const { return table.totalPower(); }
  Bounds3 segmentBounds(int i) const { return curve.segment(i).hull.expanded(segmentRadius[i]); }
};

class GlowField {
 public:
  GlowField() = default;
  GlowField(std::span<const GlowStrandInput> strands, const GasLibrary& gases = GasLibrary::builtin());

  // Re-solves every strand with new settings (one per strand) keeping the geometry: what a
  // physics slider tick costs. Parallel over strands (TBB), deterministic.
  void resolve(std::span<const DischargeSettings> settings, const GasLibrary& gases = GasLibrary::builtin());

  size_t strandCount() const { return strands_.size(); }
  const GlowStrand& strand(size_t i) const { return strands_[i]; }
  const Bounds3& bounds() const { return bounds_; }
  double totalPower() const { return strandCdf_.empty() ? 0.0 : strandCdf_.back(); }
  // What the solver did over the whole field: every strand's diagnostics merged.
  StrandDiagnostics diagnostics() const;

  // --- Point queries ---------------------------------------------------------------------
  // RGB emission at x, summed over the strands whose active region holds it.
  Vec3 emission(const Vec3& x) const;
  Vec3 strandEmission(size_t strand, const Vec3& x) const;
  // strandEmission and strandPdf of one point from one closest-point query (a BSDF-sampled
  // ray's line-integral sample needs both for its MIS weight).
  struct EmissionAndPdf {
    Vec3 emission{0.0};
    double pdf = 0.0;
  };
  EmissionAndPdf strandEmissionAndPdf(size_t strand, const Vec3& x) const;
  // The closest point (s, r) of the strand's curve to x.
  CurvePoint closestPoint(size_t strand, const Vec3& x) const;
  // A lower bound of the distance from x to the active regions (0 inside): sphere tracing
  // never steps over the level set r = R(s).
  double activeRegionDistance(const Vec3& x) const;
  double activeRegionDistance(size_t strand, const Vec3& x) const;

  // --- Along a strand (a ray's line integral) ----------------------------------------------
  // Gamma, w, alpha, c_x alpha Gamma at arc length s, in the strand's evaluation mode.
  StrandSample profile(size_t strand, double s) const;
  // Where the ray o + tau d (|d| = 1, 0 <= tau <= tauMax) passes closest to the strand's curve,
  // with the curve's (s, distance) there: the renderer concentrates its line-integral samples
  // around it, where the Gaussian cross-section puts the light (MODEL.md section 4).
  RayApproach closestApproach(size_t strand, const Vec3& origin, const Vec3& direction, double tauMax) const {
    return strands_[strand].curve.closestApproach(origin, direction, tauMax);
  }
  const Vec3& colour(size_t strand) const { return strands_[strand].colour; }

  // --- Light sampling by power -------------------------------------------------------------
  // Strand by total power (uStrand), s by its power CDF (uArc), then r and the angle from the
  // truncated Gaussian cross-section (uDisc). pdf = 0 when the glow emits nothing.
  EmissionSample sampleEmission(double uStrand, double uArc, const Vec2& uDisc) const;
  // The density, per unit volume, with which sampleEmission proposes x: the mixture over strands.
  double emissionPdf(const Vec3& x) const;
  // The density with which sampleEmission proposes x from strand `strand`, selection
  // probability included: the EmissionSample::pdf of that strand's points.
  double strandPdf(size_t strand, const Vec3& x) const;
  double strandSelectionProbability(size_t strand) const;

 private:
  bool beyondEnds(const GlowStrand& g, const CurvePoint& p, const Vec3& x) const;
  // Emission and pdf at x of strand `strand`, whose closest point to x is p (inside its bounds,
  // within its end planes).
  Vec3 emissionAt(size_t strand, const CurvePoint& p) const;
  double pdfAt(size_t strand, const CurvePoint& p, const Vec3& x) const;

  std::vector<GlowStrand> strands_;
  std::vector<double> strandCdf_;  // running sum of strand powers
  Bounds3 bounds_;
  StrandBvh bvh_;
};

}  // namespace glow
