#include "discharge/dense_output_error.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"
#include "discharge/strand_solver.h"

namespace glow {

namespace {

// An end of a piece of the dense output: a node, or a knot (where the slope of ln Gamma may
// change, and no smooth run crosses).
struct PieceEnd {
  double s = 0.0;
  const StrandNode* state = nullptr;
  double rateBefore = 0.0, rateAfter = 0.0;
  bool knot = false;
};

std::vector<PieceEnd> pieceEnds(const StrandTable& table) {
  std::vector<PieceEnd> ends;
  ends.reserve(table.nodes().size() + table.knots().size());
  size_t k = 0;
  for (int64_t n = 0; n <= table.intervals(); ++n) {
    const double s = table.nodePosition(n);
    for (; k < table.knots().size() && table.knots()[k].s < s; ++k) {
      const InteriorKnot& knot = table.knots()[k];
      ends.push_back({knot.s, &knot.state, knot.rateBefore, knot.state.rate, true});
    }
    const StrandNode& node = table.nodes()[static_cast<size_t>(n)];
    ends.push_back({s, &node, node.rate, node.rate, false});
  }
  return ends;
}

// The Hermite interpolant through (x_j, f_j, f'_j), j < 3, at x: Newton's form on the doubled
// nodes x0 x0 x1 x1 x2 x2, whose first divided differences at a repeated node are the slopes.
double quinticHermite(const double (&x)[3], const double (&f)[3], const double (&slope)[3], double at) {
  double z[6], d[6];
  for (int j = 0; j < 3; ++j) {
    z[2 * j] = z[2 * j + 1] = x[j];
    d[2 * j] = d[2 * j + 1] = f[j];
  }
  double coefficient[6] = {d[0]};
  for (int order = 1; order < 6; ++order) {
    for (int j = 5; j >= order; --j)
      d[j] = order == 1 && z[j] == z[j - 1] ? slope[j / 2] : (d[j] - d[j - 1]) / (z[j] - z[j - order]);
    coefficient[order] = d[order];
  }
  double y = coefficient[5];
  for (int j = 4; j >= 0; --j) y = y * (at - z[j]) + coefficient[j];
  return y;
}

// The piece j (ends j and j + 1) and the neighbour at index `other`, in order of s, with the
// slopes of ln Gamma on the piece's side (its own ends keep those its cubic uses).
struct Triple {
  const PieceEnd* e[3];
  double rate[3];
};
Triple tripleFor(const std::vector<PieceEnd>& ends, size_t j, size_t other) {
  const PieceEnd &a = ends[j], &b = ends[j + 1], &o = ends[other];
  if (other < j) return {{&o, &a, &b}, {o.rateAfter, a.rateAfter, b.rateBefore}};
  return {{&a, &b, &o}, {a.rateAfter, b.rateBefore, o.rateBefore}};
}

}  // namespace

double denseOutputError(const StrandTable& table) {
  const std::vector<PieceEnd> ends = pieceEnds(table);
  if (ends.size() < 3) return kInfinity;
  double peak = 0.0;
  for (const PieceEnd& e : ends) peak = std::max(peak, e.state->gamma);
  const double lnSaturation = std::log(std::max(table.saturatedCurrent(), 1e-300));
  double err = 0.0;
  auto worse = [&err](double e) { err = std::isnan(e) ? kInfinity : std::max(err, e); };  // NaN: unknown
  for (size_t j = 0; j + 1 < ends.size(); ++j) {
    const PieceEnd &a = ends[j], &b = ends[j + 1];
    // A piece within rounding of no width (a knot on a node) has no error to speak of.
    if (!(b.s - a.s > 1e-9 * table.length())) continue;
    // A neighbour on either side within the piece's smooth run (no knot between), at least an
    // eighth of the piece away (closer, the quintic's divided differences amplify rounding);
    // without one, across the knot (conservative: the quintic then sees the kink).
    size_t neighbours[2];
    int count = 0;
    const double minGap = 0.125 * (b.s - a.s);
    auto left = [&](bool withinRun) {
      for (size_t i = j; i > 0; --i) {
        if (withinRun && ends[i].knot) return;
        if (a.s - ends[i - 1].s >= minGap) return void(neighbours[count++] = i - 1);
      }
    };
    auto right = [&](bool withinRun) {
      for (size_t i = j + 1; i + 1 < ends.size(); ++i) {
        if (withinRun && ends[i].knot) return;
        if (ends[i + 1].s - b.s >= minGap) return void(neighbours[count++] = i + 1);
      }
    };
    left(true);
    right(true);
    if (count == 0) {
      left(false);
      right(false);
    }
    const double lnVisible = std::log(StrandSolver::kVisible * peak);
    for (int k = 0; k < count; ++k) {
      const Triple t = tripleFor(ends, j, neighbours[k]);
      double x[3], lnGamma[3], widthSq[3], widthRate[3];
      bool finite = true;  // a current of zero (ln Gamma = -inf) has no relative error to judge
      for (int i = 0; i < 3; ++i) {
        const StrandNode& n = *t.e[i]->state;
        x[i] = t.e[i]->s;
        lnGamma[i] = n.lnGamma;
        widthSq[i] = n.widthSq;
        widthRate[i] = n.widthRate;
        finite = finite && std::isfinite(n.lnGamma);
      }
      {
        const double s = 0.5 * (a.s + b.s);
        const StrandState dense = table.at(s);
        const double w = std::clamp(quinticHermite(x, widthSq, widthRate, s), a.state->widthSq, b.state->widthSq);
        if (w > 0.0) worse(std::abs(dense.widthSq - w) / w);
        if (finite && dense.gamma > 0.0) {  // where either is visible
          const double l = std::min(quinticHermite(x, lnGamma, t.rate, s), lnSaturation);
          const double lnDense = std::min(std::log(dense.gamma), lnSaturation);
          if (std::isnan(l) || l >= lnVisible || lnDense >= lnVisible) worse(std::abs(lnDense - l));
        }
      }
    }
  }
  return err;
}

}  // namespace glow
