#include "discharge/strand_curve.h"

#include <algorithm>
#include <utility>

namespace glow {

namespace {

// 5-point Gauss-Legendre on [0, 1].
constexpr std::array<double, 5> kNodes{0.04691007703066800, 0.2307653449471585, 0.5,
                                       0.7692346550528415, 0.9530899229693320};
constexpr std::array<double, 5> kWeights{0.1184634425280945, 0.2393143352496832, 0.2844444444444444,
                                         0.2393143352496832, 0.1184634425280945};

double distanceSq(const Vec3& a, const Vec3& b) {
  const Vec3 d = a - b;
  return glm::dot(d, d);
}

// The root of f on [a, b], where f rises through zero (f(a) <= 0 <= f(b)), by Newton from t
// safeguarded by bisection; `fdf(t)` returns {f, f'}: the arc length's inverse and the closest
// points' minima. Newton's error after a step h is about (f'' / 2 f') h^2, of order h^2 on the
// curve's unit parameter range, so a step under kConverged ends the search: t to about 1e-14,
// without the evaluation that would confirm it (and without the bisection a converged step
// rounding onto the bracket's end used to set off). Where f' is about 0 (a closest point near the
// centre of curvature) Newton is slower and t only good to about the step, where the distance it
// minimises hardly changes.
template <typename FDF>
double increasingRoot(double a, double b, double t, FDF&& fdf) {
  constexpr double kConverged = 1e-7;
  t = std::clamp(t, a, b);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const auto [ft, slope] = fdf(t);
    if (ft < 0.0) a = t; else b = t;
    const bool newton = slope > 0.0;
    double next = newton ? t - ft / slope : 0.5 * (a + b);
    if (newton && std::abs(next - t) < kConverged) return std::clamp(next, a, b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - t) < 1e-14) return next;
    t = next;
  }
  return t;
}

// The control points of the part of `c` over [t0, t1]: two de Casteljau splits.
CubicBezier subCurve(const CubicBezier& c, double t0, double t1) {
  auto splitRight = [](const CubicBezier& b, double t) {  // part over [t, 1]
    const Vec3 p01 = glm::mix(b.p[0], b.p[1], t), p12 = glm::mix(b.p[1], b.p[2], t),
               p23 = glm::mix(b.p[2], b.p[3], t);
    const Vec3 p012 = glm::mix(p01, p12, t), p123 = glm::mix(p12, p23, t);
    return CubicBezier{{glm::mix(p012, p123, t), p123, p23, b.p[3]}};
  };
  auto splitLeft = [](const CubicBezier& b, double t) {  // part over [0, t]
    const Vec3 p01 = glm::mix(b.p[0], b.p[1], t), p12 = glm::mix(b.p[1], b.p[2], t),
               p23 = glm::mix(b.p[2], b.p[3], t);
    const Vec3 p012 = glm::mix(p01, p12, t), p123 = glm::mix(p12, p23, t);
    return CubicBezier{{b.p[0], p01, p012, glm::mix(p012, p123, t)}};
  };
  const CubicBezier right = splitRight(c, t0);
  return t0 < 1.0 ? splitLeft(right, (t1 - t0) / (1.0 - t0)) : right;
}

}  // namespace

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double u = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + u * ab));
}

double CurveSegment::distanceBound(const Vec3& x) const {
  return std::max(distanceToSegment(x, a, b) - deviation, hull.distance(x));
}

StrandCurve::PowerBasis::PowerBasis(const CubicBezier& b) {
  // From the control points' differences, which are exact for nearby points (a small strand far
  // from the origin keeps the relative accuracy of its derivatives).
  const Vec3 d0 = b.p[1] - b.p[0], d1 = b.p[2] - b.p[1], d2 = b.p[3] - b.p[2];
  c = {b.p[0], 3.0 * d0, 3.0 * (d1 - d0), d2 - 2.0 * d1 + d0};
  // B' = c1 + 2 c2 t + 3 c3 t^2, so |B'|^2 = |c1|^2 + 4 c1.c2 t + (4|c2|^2 + 6 c1.c3) t^2
  //                                      + 12 c2.c3 t^3 + 9 |c3|^2 t^4.
  speedSq = {glm::dot(c[1], c[1]), 4.0 * glm::dot(c[1], c[2]), 4.0 * glm::dot(c[2], c[2]) + 6.0 * glm::dot(c[1], c[3]),
             12.0 * glm::dot(c[2], c[3]), 9.0 * glm::dot(c[3], c[3])};
}

StrandCurve::StrandCurve(const CubicBezier& bezier) : bezier_(bezier), power_(bezier) {
  for (int k = 0; k < kSegments; ++k) {
    const CubicBezier q = subCurve(bezier_, static_cast<double>(k) / kSegments, static_cast<double>(k + 1) / kSegments);
    CurveSegment& seg = segments_[k];
    seg.a = q.p[0];
    seg.b = q.p[3];
    seg.chord = glm::length(seg.b - seg.a);
    if (seg.chord > 0.0) seg.direction = (seg.b - seg.a) / seg.chord;
    // A hair of relative padding covers the round-off of the de Casteljau split.
    seg.deviation = std::max(distanceToSegment(q.p[1], q.p[0], q.p[3]), distanceToSegment(q.p[2], q.p[0], q.p[3])) *
                        (1.0 + 1e-9) +
                    1e-12 * glm::length(q.p[3] - q.p[0]);
    for (const Vec3& p : q.p) seg.hull.extend(p);
    seg.hull = seg.hull.expanded(1e-12 * glm::length(q.p[3] - q.p[0]));  // the same hair
  }
  for (int i = 0; i <= kClosestSamples; ++i) {
    samples_[i] = position(static_cast<double>(i) / kClosestSamples);
    sampleDerivatives_[i] = derivative(static_cast<double>(i) / kClosestSamples);
  }
  arcTable_[0] = 0.0;
  for (int j = 0; j < kArcIntervals; ++j) {
    const double a = static_cast<double>(j) / kArcIntervals, h = 1.0 / kArcIntervals;
    double sum = 0.0;
    for (int q = 0; q < 5; ++q) sum += kWeights[q] * speed(a + kNodes[q] * h);
    arcTable_[j + 1] = arcTable_[j] + sum * h;
  }
}

double StrandCurve::arcLength(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  const int j = std::min(kArcIntervals - 1, static_cast<int>(t * kArcIntervals));
  const double a = static_cast<double>(j) / kArcIntervals, h = t - a;
  double sum = 0.0;
  for (int q = 0; q < 5; ++q) sum += kWeights[q] * speed(a + kNodes[q] * h);
  return arcTable_[j] + sum * h;
}

double StrandCurve::parameterAt(double s) const {
  if (s <= 0.0) return 0.0;
  if (s >= length()) return 1.0;
  const int j = static_cast<int>(std::upper_bound(arcTable_.begin(), arcTable_.end(), s) -
                                 arcTable_.begin()) - 1;
  double a = static_cast<double>(j) / kArcIntervals, b = a + 1.0 / kArcIntervals;
  const double sa = arcTable_[j], sb = arcTable_[j + 1];
  const double t = a + (b - a) * (s - sa) / std::max(sb - sa, 1e-300);
  return increasingRoot(a, b, t, [&](double u) { return std::pair{arcLength(u) - s, speed(u)}; });
}

Vec3 StrandCurve::unitTangent(double t) const {
  const Vec3 d = power_.derivative(t);
  const double len = glm::length(d);
  return len > 0.0 ? d / len : Vec3(0.0, 0.0, 1.0);
}

Vec3 StrandCurve::curvatureVector(double t) const {
  // dT/ds = (B'' - (B'' . T) T) / |B'|^2.
  const Vec3 d1 = power_.derivative(t), d2 = power_.secondDerivative(t);
  const double speedSq = glm::dot(d1, d1);
  if (!(speedSq > 0.0)) return Vec3(0.0);
  const Vec3 tangent = d1 / std::sqrt(speedSq);
  return (d2 - glm::dot(d2, tangent) * tangent) / speedSq;
}

// The minimum over [a, b] of a function whose derivative is f: its end if f keeps one sign
// (fa = f(a), fb = f(b)), else the root of f (increasingRoot). `fdf(t)` returns {f, f'}.
template <typename FDF>
double minimiseOnBracket(double a, double b, double fa, double fb, double t, FDF&& fdf) {
  if (fa >= 0.0 && fb >= 0.0) return a;
  if (fa <= 0.0 && fb <= 0.0) return b;
  if (fa > 0.0) return std::nan("");  // a maximum inside: the caller compares the ends
  return increasingRoot(a, b, t, fdf);
}

double StrandCurve::refine(const Vec3& x, int i) const {
  const int ia = std::max(0, i - 1), ib = std::min(kClosestSamples, i + 1);
  const double a = static_cast<double>(ia) / kClosestSamples, b = static_cast<double>(ib) / kClosestSamples;
  // (B - x) . B' is the half-derivative of |B - x|^2; its derivative is |B'|^2 + (B - x) . B''.
  // At the bracket's ends, samples the curve keeps.
  const double fa = glm::dot(samples_[ia] - x, sampleDerivatives_[ia]);
  const double fb = glm::dot(samples_[ib] - x, sampleDerivatives_[ib]);
  // Newton starts at the vertex of the parabola through the three samples' |B - x|^2: an error
  // of O(h^2) instead of O(h), two or three iterations fewer.
  double seed = static_cast<double>(i) / kClosestSamples;
  if (ia < i && i < ib) {
    const double d0 = distanceSq(samples_[ia], x), d1 = distanceSq(samples_[i], x), d2 = distanceSq(samples_[ib], x);
    const double curvature = d0 - 2.0 * d1 + d2;
    if (curvature > 0.0) seed += std::clamp(0.5 * (d0 - d2) / curvature, -1.0, 1.0) / kClosestSamples;
  }
  const double m = minimiseOnBracket(a, b, fa, fb, seed, [&](double u) {
    const Vec3 r = power_.position(u) - x, d1 = power_.derivative(u);
    return std::pair{glm::dot(r, d1), glm::dot(d1, d1) + glm::dot(r, power_.secondDerivative(u))};
  });
  if (!std::isnan(m)) return m;
  return distanceSq(samples_[ia], x) < distanceSq(samples_[ib], x) ? a : b;
}

void StrandCurve::searchSegment(const Vec3& x, int k, Best& best) const {
  constexpr int kPerSegment = kClosestSamples / kSegments;
  static_assert(kPerSegment * kSegments == kClosestSamples);
  const int first = k * kPerSegment, last = first + kPerSegment;
  std::array<double, kPerSegment + 3> d2;  // samples first - 1 .. last + 1
  for (int i = first - 1; i <= last + 1; ++i)
    d2[i - first + 1] = i < 0 || i > kClosestSamples ? kInfinity : distanceSq(samples_[i], x);
  for (int i = first; i <= last; ++i) {
    const double here = d2[i - first + 1];
    if (!(here <= d2[i - first] && here <= d2[i - first + 2])) continue;  // not a discrete local minimum
    const double t = refine(x, i);
    const Vec3 p = position(t);
    const double candidate = distanceSq(p, x);
    if (candidate < best.d2) best = {t, p, candidate};
  }
}

CurvePoint StrandCurve::closestPoint(const Vec3& x) const {
  // Branch and bound: the segment whose box is nearest first, then, in index order, every other
  // segment whose box and capsule bounds do not rule it out. A skipped segment's own samples
  // refine to points of that segment, no nearer than its bound; its end samples are shared
  // with the neighbours, which search them. So the result is the exhaustive search's, up to
  // exact ties between segments.
  std::array<double, kSegments> boxD2;
  int nearest = 0;
  for (int k = 0; k < kSegments; ++k) {
    const Vec3 d = glm::max(glm::max(segments_[k].hull.lo - x, x - segments_[k].hull.hi), Vec3(0.0));
    boxD2[k] = glm::dot(d, d);
    if (boxD2[k] < boxD2[nearest]) nearest = k;
  }
  Best best;
  searchSegment(x, nearest, best);
  for (int k = 0; k < kSegments; ++k) {
    if (k == nearest || boxD2[k] >= best.d2) continue;
    const double bound = distanceToSegment(x, segments_[k].a, segments_[k].b) - segments_[k].deviation;
    if (bound > 0.0 && bound * bound >= best.d2) continue;
    searchSegment(x, k, best);
  }
  return {best.t, arcLength(best.t), std::sqrt(best.d2), best.position};
}

CurvePoint StrandCurve::closestPointExhaustive(const Vec3& x) const {
  Best best;
  for (int k = 0; k < kSegments; ++k) searchSegment(x, k, best);
  return {best.t, arcLength(best.t), std::sqrt(best.d2), best.position};
}

RayApproach StrandCurve::closestApproach(const Vec3& origin, const Vec3& direction, double tauMax) const {
  auto tauOf = [&](const Vec3& p) { return std::clamp(glm::dot(p - origin, direction), 0.0, tauMax); };
  auto gapOf = [&](const Vec3& p) { return p - (origin + tauOf(p) * direction); };
  auto gap = [&](double t) { return gapOf(position(t)); };  // B(t) minus its projection onto the ray segment
  // phi(t) = |gap(t)|^2 with the ray parameter eliminated. Half its derivative is B' . gap (the
  // projection's own change is perpendicular to gap); where the projection is not clamped the
  // second derivative adds |B'|^2 - (B' . d)^2, else |B'|^2.
  auto fdf = [&](double t) {
    const Vec3 d1 = power_.derivative(t), g = gap(t);
    const double along = glm::dot(position(t) - origin, direction);
    const double inside = along > 0.0 && along < tauMax ? sqr(glm::dot(d1, direction)) : 0.0;
    return std::pair{glm::dot(d1, g), glm::dot(d1, d1) - inside + glm::dot(power_.secondDerivative(t), g)};
  };
  double bestT = 0.0, bestD2 = kInfinity;
  std::array<double, kClosestSamples + 1> d2{};
  for (int i = 0; i <= kClosestSamples; ++i) {
    const Vec3 g = gapOf(samples_[i]);
    d2[i] = glm::dot(g, g);
  }
  for (int i = 0; i <= kClosestSamples; ++i) {
    const bool localMin = (i == 0 || d2[i] <= d2[i - 1]) && (i == kClosestSamples || d2[i] <= d2[i + 1]);
    if (!localMin) continue;
    const double a = static_cast<double>(std::max(0, i - 1)) / kClosestSamples;
    const double b = static_cast<double>(std::min(kClosestSamples, i + 1)) / kClosestSamples;
    double t = minimiseOnBracket(a, b, fdf(a).first, fdf(b).first, static_cast<double>(i) / kClosestSamples, fdf);
    if (std::isnan(t)) t = glm::dot(gap(a), gap(a)) < glm::dot(gap(b), gap(b)) ? a : b;
    const double candidate = glm::dot(gap(t), gap(t));
    if (candidate < bestD2) {
      bestD2 = candidate;
      bestT = t;
    }
  }
  const Vec3 p = position(bestT);
  return {tauOf(p), {bestT, arcLength(bestT), std::sqrt(bestD2), p}};
}

}  // namespace glow
