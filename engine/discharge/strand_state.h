#pragma once
// The state integrated along a strand (MODEL.md sections 2-3): the electron current, the squared
// channel width, and the power emitted so far, which is the (unnormalised) CDF light sampling
// inverts. Integrating the power with the state keeps the CDF exactly as accurate as the state.
#include <cmath>

namespace glow {

struct StrandState {
  double gamma = 0.0;    // Gamma(s) [1/s]
  double widthSq = 0.0;  // w(s)^2 [m^2]
  double power = 0.0;    // Q(s) = integral_0^s c_x alpha Gamma ds' [W, renderer units]

  StrandState& operator+=(const StrandState& o) {
    gamma += o.gamma;
    widthSq += o.widthSq;
    power += o.power;
    return *this;
  }
  friend StrandState operator+(StrandState a, const StrandState& b) { return a += b; }
  friend StrandState operator-(const StrandState& a, const StrandState& b) {
    return {a.gamma - b.gamma, a.widthSq - b.widthSq, a.power - b.power};
  }
  friend StrandState operator*(double h, const StrandState& a) {
    return {h * a.gamma, h * a.widthSq, h * a.power};
  }
};

}  // namespace glow
