#pragma once
// The geometry of one strand: its cubic Bezier (MODEL.md section 1) parametrised by arc length s,
// the closest point to a query (the (s, r) of MODEL.md section 2's emission), and hull bounds.
#include <algorithm>
#include <array>
#include <cmath>

#include "discharge/bounds.h"
#include "strands/bezier.h"

namespace glow {

struct CurvePoint {
  double t = 0.0;         // Bezier parameter
  double s = 0.0;         // arc length from the root
  double distance = 0.0;  // r, distance from the query
  Vec3 position{0.0};     // B(t)
};

struct RayApproach {
  double tau = 0.0;       // ray parameter of the closest approach
  CurvePoint curve;       // the curve's point there; curve.distance is the distance between them
};

// The distance from p to the line segment [a, b].
double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b);

// The curve over one t interval [k/K, (k+1)/K] of StrandCurve::kSegments: its chord and the
// largest distance of the sub-curve's control points from the chord. By the convex hull property
// the sub-curve lies inside the capsule (chord, deviation) and inside `hull`, so a point at
// distance d from the capsule is at least d from every point of the segment.
struct CurveSegment {
  Vec3 a{0.0}, b{0.0};     // B(k/K), B((k+1)/K)
  Vec3 direction{0.0};     // (b - a) / |b - a|, zero for a degenerate chord
  double chord = 0.0;      // |b - a|
  double deviation = 0.0;  // >= max distance of the sub-curve from the chord
  Bounds3 hull;            // box of the sub-curve's control points
  // A lower bound of the distance from x to the segment's curve.
  double distanceBound(const Vec3& x) const;
};

class StrandCurve {
 public:
  // Uniform t intervals of the arc-length table, each integrated by 5-point Gauss-Legendre.
  static constexpr int kArcIntervals = 16;
  // Uniform t segments: the glow's bounds (GlowField, GlowAccel) and the closest-point search's
  // branch and bound.
  static constexpr int kSegments = 8;
  // Uniform t samples that seed the closest-point search (kClosestSamples / kSegments per segment).
  static constexpr int kClosestSamples = 32;

  StrandCurve() = default;
  explicit StrandCurve(const CubicBezier& bezier);

  const CubicBezier& bezier() const { return bezier_; }
  double length() const { return arcTable_.back(); }

  double arcLength(double t) const;     // s(t)
  double parameterAt(double s) const;   // t(s), Newton on s(t) safeguarded by bisection
  Vec3 position(double t) const { return power_.position(t); }
  Vec3 derivative(double t) const { return power_.derivative(t); }  // B'(t)
  Vec3 unitTangent(double t) const;
  // dT/ds, the curvature vector: its length is the curvature, it points to the centre.
  Vec3 curvatureVector(double t) const;

  // Global minimum of |B(t) - x| over t in [0, 1]: every discrete local minimum of
  // kClosestSamples samples is refined by safeguarded Newton on (B - x) . B' = 0. The segment
  // with the nearest box is searched first, the others only where their bounds do not exceed
  // the best distance found (branch and bound), so a query near the curve searches one or two
  // of the kSegments.
  CurvePoint closestPoint(const Vec3& x) const;
  // The same search over every segment: the reference the tests and benchmarks compare with.
  CurvePoint closestPointExhaustive(const Vec3& x) const;

  // Where a ray o + tau d (|d| = 1, tau in [0, tauMax]) passes closest to the curve: the pair
  // (tau, t) minimising |o + tau d - B(t)|, for importance sampling a ray's line integral near
  // its closest approach. Seeds from kClosestSamples curve samples, then alternates projecting
  // onto the ray and safeguarded Newton on the curve parameter.
  RayApproach closestApproach(const Vec3& origin, const Vec3& direction, double tauMax) const;

  const CurveSegment& segment(int k) const { return segments_[k]; }

 private:
  // The Bezier in the power basis, B(t) = c0 + c1 t + c2 t^2 + c3 t^3 (Horner: about half the
  // operations of the Bernstein form), and |B'(t)|^2 as a quartic, for the searches' inner loops.
  struct PowerBasis {
    std::array<Vec3, 4> c{};
    std::array<double, 5> speedSq{};  // coefficients of t^0 .. t^4
    explicit PowerBasis(const CubicBezier& b = {});
    Vec3 position(double t) const { return c[0] + t * (c[1] + t * (c[2] + t * c[3])); }
    Vec3 derivative(double t) const { return c[1] + t * (2.0 * c[2] + t * (3.0 * c[3])); }
    Vec3 secondDerivative(double t) const { return 2.0 * c[2] + t * (6.0 * c[3]); }
    double speed(double t) const {
      const double q = speedSq[0] + t * (speedSq[1] + t * (speedSq[2] + t * (speedSq[3] + t * speedSq[4])));
      return std::sqrt(std::max(q, 0.0));
    }
  };
  double speed(double t) const { return power_.speed(t); }
  // The local minimum of |B(t) - x| near the discrete local minimum at sample i, bracketed by
  // samples i - 1 and i + 1.
  double refine(const Vec3& x, int i) const;
  // The closest point found so far: its parameter, B(t) and |B(t) - x|^2.
  struct Best {
    double t = 0.0;
    Vec3 position{0.0};
    double d2 = kInfinity;
  };
  // Refines the discrete local minima of segment k's samples; keeps the closest in `best`.
  void searchSegment(const Vec3& x, int k, Best& best) const;

  CubicBezier bezier_;
  PowerBasis power_;
  std::array<Vec3, kClosestSamples + 1> samples_{};  // B(i / kClosestSamples): the searches' seeds
  std::array<Vec3, kClosestSamples + 1> sampleDerivatives_{};  // B'(i / kClosestSamples)
  std::array<double, kArcIntervals + 1> arcTable_{};
  std::array<CurveSegment, kSegments> segments_{};
};

}  // namespace glow
