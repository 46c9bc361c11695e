#include "discharge/strand_curve.h"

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

StrandCurve::StrandCurve(const CubicBezier& bezier) : bezier_(bezier) {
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
  double t = a + (b - a) * (s - sa) / std::max(sb - sa, 1e-300);
  for (int iteration = 0; iteration < 30; ++iteration) {
    const double f = arcLength(t) - s;
    if (std::abs(f) <= 1e-15 * length()) return t;
    if (f > 0.0) b = t; else a = t;
    const double v = speed(t);
    double next = v > 0.0 ? t - f / v : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - t) < 1e-15) return next;
    t = next;
  }
  return t;
}

Vec3 StrandCurve::unitTangent(double t) const {
  const Vec3 d = bezier_.derivative(t);
  const double len = glm::length(d);
  return len > 0.0 ? d / len : Vec3(0.0, 0.0, 1.0);
}

Vec3 StrandCurve::curvatureVector(double t) const {
  // dT/ds = (B'' - (B'' . T) T) / |B'|^2.
  const Vec3 d1 = bezier_.derivative(t), d2 = bezier_.secondDerivative(t);
  const double speedSq = glm::dot(d1, d1);
  if (!(speedSq > 0.0)) return Vec3(0.0);
  const Vec3 tangent = d1 / std::sqrt(speedSq);
  return (d2 - glm::dot(d2, tangent) * tangent) / speedSq;
}

// The minimum over [a, b] of a function whose derivative is f (with derivative df): its end if
// f keeps one sign, else the root of f by Newton from t, safeguarded by bisection.
template <typename F, typename DF>
double minimiseOnBracket(double a, double b, double t, F&& f, DF&& df) {
  const double fa = f(a), fb = f(b);
  if (fa >= 0.0 && fb >= 0.0) return a;
  if (fa <= 0.0 && fb <= 0.0) return b;
  if (fa > 0.0) return std::nan("");  // a maximum inside: the caller compares the ends
  t = std::clamp(t, a, b);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double ft = f(t);
    if (ft < 0.0) a = t; else b = t;
    const double slope = df(t);
    double next = slope > 0.0 ? t - ft / slope : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - t) < 1e-14) return next;
    t = next;
  }
  return t;
}

double StrandCurve::refine(const Vec3& x, double a, double b, double t) const {
  // (B - x) . B' is the half-derivative of |B - x|^2.
  const double m = minimiseOnBracket(
      a, b, t, [&](double u) { return glm::dot(bezier_.position(u) - x, bezier_.derivative(u)); },
      [&](double u) {
        const Vec3 d1 = bezier_.derivative(u);
        return glm::dot(d1, d1) + glm::dot(bezier_.position(u) - x, bezier_.secondDerivative(u));
      });
  if (!std::isnan(m)) return m;
  return distanceSq(position(a), x) < distanceSq(position(b), x) ? a : b;
}

CurvePoint StrandCurve::closestPoint(const Vec3& x) const {
  std::array<double, kClosestSamples + 1> d2{};
  for (int i = 0; i <= kClosestSamples; ++i)
    d2[i] = distanceSq(position(static_cast<double>(i) / kClosestSamples), x);
  double bestT = 0.0, bestD2 = kInfinity;
  for (int i = 0; i <= kClosestSamples; ++i) {
    const bool localMin = (i == 0 || d2[i] <= d2[i - 1]) && (i == kClosestSamples || d2[i] <= d2[i + 1]);
    if (!localMin) continue;
    const double a = static_cast<double>(std::max(0, i - 1)) / kClosestSamples;
    const double b = static_cast<double>(std::min(kClosestSamples, i + 1)) / kClosestSamples;
    const double t = refine(x, a, b, static_cast<double>(i) / kClosestSamples);
    const double candidate = distanceSq(position(t), x);
    if (candidate < bestD2) {
      bestD2 = candidate;
      bestT = t;
    }
  }
  return {bestT, arcLength(bestT), std::sqrt(bestD2), position(bestT)};
}

RayApproach StrandCurve::closestApproach(const Vec3& origin, const Vec3& direction, double tauMax) const {
  auto tauOf = [&](const Vec3& p) { return std::clamp(glm::dot(p - origin, direction), 0.0, tauMax); };
  auto gap = [&](double t) {  // B(t) minus its projection onto the ray segment
    const Vec3 p = position(t);
    return p - (origin + tauOf(p) * direction);
  };
  // phi(t) = |gap(t)|^2 with the ray parameter eliminated. Half its derivative is B' . gap (the
  // projection's own change is perpendicular to gap); where the projection is not clamped the
  // second derivative adds |B'|^2 - (B' . d)^2, else |B'|^2.
  auto f = [&](double t) { return glm::dot(bezier_.derivative(t), gap(t)); };
  auto df = [&](double t) {
    const Vec3 d1 = bezier_.derivative(t);
    const double along = glm::dot(position(t) - origin, direction);
    const double inside = along > 0.0 && along < tauMax ? sqr(glm::dot(d1, direction)) : 0.0;
    return glm::dot(d1, d1) - inside + glm::dot(bezier_.secondDerivative(t), gap(t));
  };
  double bestT = 0.0, bestD2 = kInfinity;
  std::array<double, kClosestSamples + 1> d2{};
  for (int i = 0; i <= kClosestSamples; ++i) d2[i] = glm::dot(gap(double(i) / kClosestSamples), gap(double(i) / kClosestSamples));
  for (int i = 0; i <= kClosestSamples; ++i) {
    const bool localMin = (i == 0 || d2[i] <= d2[i - 1]) && (i == kClosestSamples || d2[i] <= d2[i + 1]);
    if (!localMin) continue;
    const double a = static_cast<double>(std::max(0, i - 1)) / kClosestSamples;
    const double b = static_cast<double>(std::min(kClosestSamples, i + 1)) / kClosestSamples;
    double t = minimiseOnBracket(a, b, static_cast<double>(i) / kClosestSamples, f, df);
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

Bounds3 StrandCurve::hullBounds(double t0, double t1) const {
  Bounds3 box;
  for (const Vec3& p : subCurve(bezier_, t0, t1).p) box.extend(p);
  return box;
}

}  // namespace glow
