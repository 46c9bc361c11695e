#include "discharge/strand_table.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace glow {

namespace {

// Cubic Hermite on [0, 1] through (y0, y1) with end slopes m0, m1 (already scaled by h).
double hermite(double t, double y0, double y1, double m0, double m1) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * y1 +
         (t3 - t2) * m1;
}

double clampedHermite(double t, double y0, double y1, double m0, double m1) {
  return std::clamp(hermite(t, y0, y1, m0, m1), std::min(y0, y1), std::max(y0, y1));
}

}  // namespace

StrandTable::StrandTable(const NodeGrid& grid, double gammaSat, std::vector<StrandNode> nodes,
                         std::vector<InteriorKnot> knots)
    : grid_(grid), gammaSat_(gammaSat), nodes_(std::move(nodes)), knots_(std::move(knots)) {
  power_.reserve(nodes_.size());
  for (const StrandNode& n : nodes_) power_.push_back(n.power);
  nodeS_.resize(nodes_.size());
  for (size_t n = 0; n < nodes_.size(); ++n) nodeS_[n] = grid_.position(static_cast<int64_t>(n));
  if (knots_.empty()) return;
  firstKnot_.assign(static_cast<size_t>(grid_.intervals()) + 1, 0);
  size_t k = 0;
  for (int64_t n = 0; n <= grid_.intervals(); ++n) {
    while (k < knots_.size() && knots_[k].s < nodeS_[static_cast<size_t>(n)]) ++k;
    firstKnot_[static_cast<size_t>(n)] = static_cast<int32_t>(k);
  }
  firstKnot_.back() = static_cast<int32_t>(knots_.size());
}

StrandTable::Piece StrandTable::piece(double s) const {
  Piece p;
  const int64_t i = interval(s, &p.t, &p.h);
  p.a = &nodes_[i];
  p.b = &nodes_[i + 1];
  p.rateA = p.a->rate;
  p.rateB = p.b->rate;
  p.sA = nodeS_[static_cast<size_t>(i)];
  if (firstKnot_.empty() || firstKnot_[i] == firstKnot_[i + 1]) return p;
  // Between the knots of the interval: the last at or before s starts the piece, the next ends it.
  double sB = nodeS_[static_cast<size_t>(i) + 1];
  for (int32_t k = firstKnot_[i]; k < firstKnot_[i + 1]; ++k) {
    const InteriorKnot& knot = knots_[static_cast<size_t>(k)];
    if (knot.s <= s) {
      p.a = &knot.state;
      p.rateA = knot.state.rate;
      p.sA = knot.s;
    } else {
      p.b = &knot.state;
      p.rateB = knot.rateBefore;
      sB = knot.s;
      break;
    }
  }
  p.h = sB - p.sA;
  p.t = p.h > 0.0 ? std::clamp((s - p.sA) / p.h, 0.0, 1.0) : 0.0;
  return p;
}

int64_t StrandTable::interval(double s, double* t, double* h) const {
  const int64_t i = grid_.interval(s);
  const double s0 = nodeS_[static_cast<size_t>(i)];
  *h = nodeS_[static_cast<size_t>(i) + 1] - s0;
  *t = *h > 0.0 ? std::clamp((s - s0) / *h, 0.0, 1.0) : 0.0;
  return i;
}

StrandState StrandTable::at(double s) const {
  const Piece p = piece(s);
  const StrandNode& a = *p.a;
  const StrandNode& b = *p.b;
  const double t = p.t, h = p.h;
  StrandState y;
  if (a.lnGamma > -kInfinity && b.lnGamma > -kInfinity) {
    const double lnGamma = hermite(t, a.lnGamma, b.lnGamma, h * p.rateA, h * p.rateB);
    y.gamma = std::min(std::exp(lnGamma), gammaSat_);
  } else {
    y.gamma = (1.0 - t) * a.gamma + t * b.gamma;
  }
  y.widthSq = clampedHermite(t, a.widthSq, b.widthSq, h * a.widthRate, h * b.widthRate);
  y.power = clampedHermite(t, a.power, b.power, h * a.powerDensity, h * b.powerDensity);
  return y;
}

double StrandTable::widthSqAt(double s) const {
  const Piece p = piece(s);
  return clampedHermite(p.t, p.a->widthSq, p.b->widthSq, p.h * p.a->widthRate, p.h * p.b->widthRate);
}

double StrandTable::powerCdf(double s) const {
  const double total = totalPower();
  if (!(total > 0.0)) return std::clamp(s / length(), 0.0, 1.0);
  double t = 0.0, h = 0.0;
  const int64_t i = interval(s, &t, &h);
  return ((1.0 - t) * nodes_[i].power + t * nodes_[i + 1].power) / total;
}

double StrandTable::powerPdf(double s) const {
  if (s < 0.0 || s > length()) return 0.0;
  const double total = totalPower();
  if (!(total > 0.0)) return 1.0 / length();
  double t = 0.0, h = 0.0;
  const int64_t i = interval(s, &t, &h);
  return (nodes_[i + 1].power - nodes_[i].power) / (h * total);
}

ArcLengthSample StrandTable::samplePower(double u) const {
  const double total = totalPower();
  if (!(total > 0.0)) return {u * length(), 1.0 / length()};
  // First node with Q_i > u Q(L); the sample lies in the interval before it.
  const double target = u * total;
  const auto it = std::upper_bound(power_.begin(), power_.end(), target);
  const int64_t i = std::clamp<int64_t>((it - power_.begin()) - 1, 0, intervals() - 1);
  const double s0 = nodeS_[static_cast<size_t>(i)], h = nodeS_[static_cast<size_t>(i) + 1] - s0;
  const double dq = nodes_[i + 1].power - nodes_[i].power;
  const double t = dq > 0.0 ? std::clamp((target - nodes_[i].power) / dq, 0.0, 1.0) : 0.5;
  return {std::min(length(), s0 + h * t), dq / (h * total)};
}

}  // namespace glow
