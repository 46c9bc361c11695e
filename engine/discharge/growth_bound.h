#pragma once
// An upper bound of how much a strand's current can still grow beyond arc length s:
//   A(s) >= max over s' in [s, L] of integral_s^s' k(sigma) dsigma,
// from an upper bound of k on each cell [a, b] of the strand: alpha is non-increasing along s
// (kappa >= 0 and 1/g = (1 + s/l)^2 non-decreasing), so alpha <= alpha(a), and the losses are at
// least eta + beta P_min (1/g)(a) / v0, P_min the profile's minimum over the cell; the cell that holds
// s is bounded from s itself, so the bound is tight just past where alpha falls below the losses
// (the usual end of a tip's avalanche). The cells start
// as kCells uniform in the field coordinate and are halved where alpha falls by more than half
// across one while it can still outgrow the losses, so the bound stays tight where a steep alpha
// meets the attachment (a sharp tip).
// The solver uses it to prove that a current far below its peak can never be seen again, so that
// the errors made there cannot matter (docs/solver.md, "Error control"). It costs an evaluation of
// alpha per cell, so the solver builds it only for strands whose current falls that low.
#include <vector>

#include "discharge/coefficients.h"

namespace glow {

class GrowthBound {
 public:
  static constexpr int kCells = 64;
  static constexpr int kMaxCells = 8192;

  explicit GrowthBound(const StrandCoefficients& c);

  // A(s) as above; zero when k stays negative to the end.
  double at(double s) const;
  // ln of a bound of integral_s^L exp(integral_s^t k) dt: the current still to come per unit
  // current at s, integrated over the rest of the strand (what it can still emit, with alpha(s)).
  double lnIntegralFrom(double s) const;

 private:
  size_t cellOf(double s) const;
  // The bound of k on [s, end of its cell].
  double rateFrom(double s, size_t cell) const;

  StrandCoefficients c_;
  std::vector<double> start_;       // cell starts, increasing; the last entry is L
  std::vector<double> maxRate_;     // the bound of k on each cell
  std::vector<double> fromCell_;    // A at the start of each cell, and 0 at the end of the strand
  std::vector<double> lnIntegral_;  // lnIntegralFrom at the start of each cell, -inf at the end
};

}  // namespace glow
