#pragma once
// Where along a strand next-event estimation should look from a given surface point: a density
// over arc length s proportional to the irradiance each part of the strand gives that point, as
// if each bound segment were a uniform line light on its chord (MODEL.md section 4). Drawing s
// by emitted power alone ignores the 1/d^2 and the cosine, which on a floor beside a column
// vary by 30x along it; this density follows them, and glow_emission.h mixes it with the power
// density so that a bent strand or a glossy BSDF, where the chord model is only a guess, stays
// bounded.
//
// Segment k, chord a_k + tau T_k (0 <= tau <= c_k), seen from p with normal n: with sigma the
// chord parameter from the foot of p, h its distance to the line, alpha = n . (foot - p) and
// beta = n . T, the irradiance of a uniform line of linear power lambda_k = Q_k / c_k is
//     lambda_k integral (alpha + beta sigma)+ / (h_e^2 + sigma^2)^(3/2) dsigma
//   = lambda_k [G(sigma)],   G(sigma) = (alpha sigma / h_e^2 - beta) / sqrt(h_e^2 + sigma^2),
// with h_e^2 = h^2 + w_k^2 (a point of the Gaussian cross-section lies w^2 further in the mean
// square; finite where p lies in the glow itself). A segment
// is chosen by that weight and sigma by inverting G (with sigma = h_e tan theta,
// G = A sin(theta - phi) / h_e^2: closed form), then s moves linearly with tau inside the segment.
// The density is a pure function of (strand, receiver, s), so the MIS weight of a BSDF-sampled
// ray can ask it for any point.
#include <array>

#include "discharge/glow_field.h"
#include "discharge/strand_table.h"

namespace glow {

// The surface point that receives the glow's light, and its normal on the side its BSDF
// reflects to (the side the path arrived from).
struct Receiver {
  Vec3 position{0.0};
  Vec3 normal{0.0, 0.0, 1.0};
};

class IrradianceArcDensity {
 public:
  IrradianceArcDensity(const GlowStrand& g, const Receiver& receiver);

  // False when no segment lights the receiver (all behind it): the caller keeps the power density.
  bool usable() const { return total_ > 0.0; }
  // s by u in [0, 1) and its density; only when usable().
  ArcLengthSample sample(double u) const;
  double pdf(double s) const;

 private:
  static constexpr int kSegments = GlowStrand::kBoundSegments;
  // Segment k's chord seen from the receiver (see above): the lit part [sigma0, sigma1] of the
  // chord in the foot's coordinate, G at its ends, and the linear map from sigma to s.
  struct ChordLine {
    double alpha = 0.0, beta = 0.0, heSq = 0.0;
    double sigma0 = 0.0, sigma1 = 0.0, g0 = 0.0, g1 = 0.0;
    double s0 = 0.0, sPerSigma = 0.0, sigmaAtS0 = 0.0;
    double antiderivative(double sigma) const;
    double density(double sigma) const;  // (alpha + beta sigma) / (h_e^2 + sigma^2)^(3/2) / (g1 - g0)
    double invert(double u) const;       // sigma with G(sigma) = g0 + u (g1 - g0)
  };
  const GlowStrand& strand_;
  std::array<ChordLine, kSegments> lines_{};
  std::array<double, kSegments + 1> cdf_{};  // running sum of segment weights
  double total_ = 0.0;
};

}  // namespace glow
