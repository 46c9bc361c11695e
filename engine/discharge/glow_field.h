#pragma once
// The solved glow of a scene (DESIGN.md data flow: StrandSet -> GlowField -> GlowLight): every
// strand's geometry, transport solution, colour and bounds, with the per-strand queries the
// renderer needs (MODEL.md sections 2-4): the emission of a strand at a point, the closest point
// (s, r) on a strand, and the emission profile along s for a ray's line integral. How the
// renderer samples it (by emitted power) is render/glow_emission.h; queries that sum over all
// strands serve only the tests (tests/support/glow_queries.h).
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "core/error.h"
#include "discharge/bounds.h"
#include "discharge/discharge_settings.h"
#include "discharge/gas.h"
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
  std::array<double, kBoundSegments> segmentPower{};    // Q(s_{i+1}) - Q(s_i): what segment i emits
  std::array<double, kBoundSegments> segmentWidthSq{};  // w^2 at the middle of segment i
  // Whether a ray's emission across segment i is a Gaussian in t (straight, of nearly constant
  // width and power per unit length), so the line sampler drops its defensive mixture there.
  std::array<bool, kBoundSegments> segmentProfileKnown{};
  // The glow is cut flat at the strand's ends: the strand's own closest point to a point past the
  // plane through an end, normal to the tangent there, is that end, and lights it not
  // (GlowField::tubePoint). Past the plane the strand still lights what lies within R of another
  // of its parts; `boundsGlow` when none can: every segment whose capsule reaches past the plane
  // is straight (segmentProfileKnown) and runs along the end's tangent. There the line sampler
  // aims only in front of the plane (glow_line_sampler.cpp).
  struct EndPlane {
    Vec3 point{0.0};
    Vec3 outward{0.0};  // unit: the side past the end
    bool boundsGlow = false;
  };
  std::array<EndPlane, 2> endPlanes{};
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

  // The memory a field of `strands` strands with `tableNodes` table nodes in all (each strand's
  // solver.steps + 1) takes, its inputs included: checked against the budget before anything is
  // allocated (issue 19). Throws GlowError naming the strand count and discharge.solver.steps.
  static uint64_t memoryFor(uint64_t strands, uint64_t tableNodes);
  static void requireMemoryFor(uint64_t strands, uint64_t tableNodes, int64_t maxSteps);
  // The same for one strand per item, `settingsOf(item)` giving its DischargeSettings.
  template <class Items, class SettingsOf>
  static void requireMemoryFor(const Items& items, SettingsOf settingsOf) {
    uint64_t nodes = 0;
    int64_t maxSteps = 0;
    for (const auto& item : items) {
      const int64_t steps = settingsOf(item).solver.steps;
      nodes += static_cast<uint64_t>(steps < 1 ? 1 : steps) + 1;  // steps <= 10^6 (its range)
      maxSteps = steps > maxSteps ? steps : maxSteps;
    }
    requireMemoryFor(items.size(), nodes, maxSteps);
  }

  size_t strandCount() const { return strands_.size(); }
  const GlowStrand& strand(size_t i) const { return strands_[i]; }
  const Bounds3& bounds() const { return bounds_; }
  double totalPower() const { return totalPower_; }
  // What the solver did over the whole field: every strand's diagnostics merged.
  StrandDiagnostics diagnostics() const;

  // --- Point queries ---------------------------------------------------------------------
  // RGB emission of one strand at x (zero outside its active region and beyond its end planes).
  Vec3 strandEmission(size_t strand, const Vec3& x) const;
  // The closest point (s, r) of the strand's curve to x.
  CurvePoint closestPoint(size_t strand, const Vec3& x) const;
  // The closest point when x lies in the strand's glow, the tube around the curve between its
  // end planes (inside its bounds); nullopt elsewhere. Rounded caps would be light the renderer's
  // sampler never proposes.
  std::optional<CurvePoint> tubePoint(size_t strand, const Vec3& x) const;
  // The emission at x of strand `strand` given its closest point p to x.
  Vec3 emissionAt(size_t strand, const CurvePoint& p) const;
  // A lower bound of the distance from x to the strand's active region (0 inside): sphere
  // tracing (MODEL.md section 4) and the VDB export's narrow band never step over the level set
  // r = R(s).
  double activeRegionDistance(size_t strand, const Vec3& x) const;

  // --- Along a strand (a ray's line integral) ----------------------------------------------
  // Gamma, w, alpha, c_x alpha Gamma at arc length s, in the strand's evaluation mode.
  StrandSample profile(size_t strand, double s) const;
  // profile(strand, s).activeRadius alone (no Gamma, alpha or Q): the level set's radius.
  double activeRadius(size_t strand, double s) const;
  // Where the ray o + tau d (|d| = 1, 0 <= tau <= tauMax) passes closest to the strand's curve,
  // with the curve's (s, distance) there: the renderer concentrates its line-integral samples
  // around it, where the Gaussian cross-section puts the light (MODEL.md section 4).
  RayApproach closestApproach(size_t strand, const Vec3& origin, const Vec3& direction, double tauMax) const {
    return strands_[strand].curve.closestApproach(origin, direction, tauMax);
  }
  const Vec3& colour(size_t strand) const { return strands_[strand].colour; }

 private:
  std::vector<GlowStrand> strands_;
  double totalPower_ = 0.0;
  Bounds3 bounds_;
};

}  // namespace glow
