#pragma once
// A solved strand in cached mode (MODEL.md section 3): the state at the nodes of a NodeGrid and
// dense output between them, plus the emitted-power CDF that light sampling inverts.
#include <cstdint>
#include <vector>

#include "discharge/node_grid.h"
#include "discharge/strand_state.h"

namespace glow {

struct StrandNode {
  double lnGamma = 0.0;       // ln Gamma(s_n), -inf where the current is zero
  double gamma = 0.0;         // Gamma(s_n) (exp(lnGamma); zero where that underflows)
  double widthSq = 0.0;       // w^2(s_n)
  double power = 0.0;         // Q(s_n), cumulative emitted power
  double rate = 0.0;          // k_sat(s_n): d ln Gamma / ds
  double widthRate = 0.0;     // 4 D / v(s_n): d w^2 / ds
  double alpha = 0.0;         // alpha(s_n)
  double powerDensity = 0.0;  // c_x alpha Gamma at s_n: d Q / ds
};

// A state inside a table interval where k has a kink the march landed on: where the current reaches
// saturation (d ln Gamma / ds drops from k to 0) or a knot of the ion-density profile (k' jumps).
// The dense output is piecewise there, its Hermite pieces meeting at the knot's state and slopes,
// so that an interval holding a kink keeps the order of the others (without it the interval
// holding a saturation onset converges as h: its cubic rounds the corner).
struct InteriorKnot {
  double s = 0.0;
  StrandNode state;         // its rate: the slope after the knot
  double rateBefore = 0.0;  // d ln Gamma / ds before it (k at a saturation onset; else its rate)
};

// A position along the strand drawn by emitted power, with its density in s [1/m].
struct ArcLengthSample {
  double s = 0.0;
  double pdf = 0.0;
};

class StrandTable {
 public:
  StrandTable() = default;
  // nodes[n] holds the state at grid.position(n), n = 0..grid.intervals(); knots, in order of s,
  // the kinks the march landed on (one on a node begins the interval after it).
  StrandTable(const NodeGrid& grid, double gammaSat, std::vector<StrandNode> nodes,
              std::vector<InteriorKnot> knots = {});

  double length() const { return grid_.length(); }
  int64_t intervals() const { return grid_.intervals(); }
  double nodePosition(int64_t n) const { return nodeS_.empty() ? grid_.position(n) : nodeS_[static_cast<size_t>(n)]; }
  const NodeGrid& grid() const { return grid_; }
  const std::vector<StrandNode>& nodes() const { return nodes_; }
  const std::vector<InteriorKnot>& knots() const { return knots_; }
  double saturatedCurrent() const { return gammaSat_; }

  // The piece of the dense output holding s: its ends (a node or a knot) with their slopes of
  // ln Gamma, its width h and the local coordinate t in [0, 1].
  struct Piece {
    const StrandNode* a = nullptr;
    const StrandNode* b = nullptr;
    double rateA = 0.0, rateB = 0.0;
    double sA = 0.0, h = 0.0, t = 0.0;
  };
  Piece piece(double s) const;

  // Dense output, on the piece holding s. Gamma: cubic Hermite of ln Gamma with slopes k_sat
  // (exact for constant k, and positive), linear where a node's current is zero. w^2 and Q: cubic
  // Hermite with their derivatives, clamped to the bracketing values (both are non-decreasing).
  StrandState at(double s) const;
  // Only w^2(s) of at(s): what the line sampler and light sampling need, without Gamma's logs.
  double widthSqAt(double s) const;

  // The light sampling distribution: Q(s) / Q(L) interpolated linearly between the nodes, so
  // the density is piecewise constant, (Q_{n+1} - Q_n) / ((s_{n+1} - s_n) Q(L)), and inverting
  // it is exact.
  double totalPower() const { return nodes_.empty() ? 0.0 : nodes_.back().power; }
  double powerCdf(double s) const;
  double powerPdf(double s) const;
  ArcLengthSample samplePower(double u) const;

  // An upper bound of w^2 over [0, s] for conservative bounds: the value at the end of the
  // interval holding s (w^2 is non-decreasing and the dense output stays below it). Exactly at a
  // node the interval found may be the one before, off by rounding: callers pad their bounds.
  double widthSqBound(double s) const { return nodes_[grid_.interval(s) + 1].widthSq; }

 private:
  // Interval n holding s, its width h and the local coordinate t in [0, 1].
  int64_t interval(double s, double* t, double* h) const;

  NodeGrid grid_;
  double gammaSat_ = 0.0;
  std::vector<StrandNode> nodes_;
  std::vector<InteriorKnot> knots_;
  std::vector<int32_t> firstKnot_;  // knots of interval n: [firstKnot_[n], firstKnot_[n + 1]); empty without knots
  std::vector<double> power_;    // Q at the nodes, contiguous for samplePower's binary search
  std::vector<double> nodeS_;    // s_n = grid_.position(n): a lookup is a load, not an exp
};

}  // namespace glow
