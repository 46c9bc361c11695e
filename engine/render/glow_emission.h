#pragma once
// Next-event estimation of the glow (MODEL.md section 4): points drawn by emitted power, and the
// density with which they are drawn. A strand is chosen by its total power P_i / P, the arc
// length s by the strand's power CDF or, seen from a receiver nearer its bounds than its length,
// by a mixture of it and the irradiance the strand's parts give the receiver
// (irradiance_arc_density.h), then (r, phi) from
// the truncated Gaussian cross-section; the density in volume measure is
//     p_N,i(x) = (P_i / P) p(s) p(r, phi) / J,   J = 1 - offset . dT/ds,
//     p(s) = p_Q(s)  or  m p_Q(s) + (1 - m) p_E(s | receiver)
// (the tube is thicker on the outer side of a bend). The solved GlowField says what the glow
// is; this says how the renderer samples it, beside the glow light that uses it.
#include <cstddef>
#include <optional>
#include <vector>

#include "discharge/glow_field.h"
#include "render/irradiance_arc_density.h"

namespace glow {

// A point drawn by emitted power. With e its strand's emission there (GlowEmissionSampler::
// emissionOf: a function of strand, s and r, evaluated only for the points a caller keeps),
// e / pdf is an unbiased estimate of the glow's total emission integral (one strand per sample,
// chosen with probability P_i / P).
struct EmissionSample {
  Vec3 position{0.0};
  double pdf = 0.0;    // per unit volume, including the strand's selection probability
  size_t strand = 0;
  double s = 0.0;
  double r = 0.0;
};

class GlowEmissionSampler {
 public:
  GlowEmissionSampler() = default;
  // Keeps a reference to `field`, which must outlive the sampler (GlowLight owns both).
  explicit GlowEmissionSampler(const GlowField& field);

  // The power density's share of the mixture when a receiver is known: enough that where the
  // chord model is off (a bent strand, power that changes along a segment, a glossy lobe)
  // e / p stays within 1 / m of what power sampling gives.
  static constexpr double kPowerShare = 0.1;

  // Strand by total power (uStrand), s by its power CDF or the mixture toward `receiver` (uArc),
  // then r and the angle from the truncated Gaussian cross-section (uDisc). pdf = 0 when the
  // glow emits nothing.
  EmissionSample sample(double uStrand, double uArc, const Vec2& uDisc,
                        const std::optional<Receiver>& receiver = std::nullopt) const;
  // The RGB emission [W/m^3, renderer units] at a point sample() drew: its strand's profile at
  // its (s, r). Next-event estimation asks for it only once the point is seen (many are below
  // the receiver's horizon or behind a surface).
  Vec3 emissionOf(const EmissionSample& point) const;

  // The density with which sample() proposes x from strand `strand` (toward the same receiver),
  // selection probability included: the EmissionSample::pdf of that strand's points.
  double strandPdf(size_t strand, const Vec3& x, const std::optional<Receiver>& receiver = std::nullopt) const;
  // strand's emission and strandPdf at x from one closest-point query (a BSDF-sampled ray's
  // line-integral sample needs both for its MIS weight).
  struct EmissionAndPdf {
    Vec3 emission{0.0};
    double pdf = 0.0;
  };
  EmissionAndPdf strandEmissionAndPdf(size_t strand, const Vec3& x,
                                      const std::optional<Receiver>& receiver = std::nullopt) const;
  double selectionProbability(size_t strand) const;

 private:
  static double mixturePdf(double powerPdf, double towardPdf);
  ArcLengthSample sampleArc(const GlowStrand& g, double u, const std::optional<Receiver>& receiver) const;
  double arcPdf(const GlowStrand& g, double s, const std::optional<Receiver>& receiver) const;
  double pdfAt(size_t strand, const CurvePoint& p, const Vec3& x, const std::optional<Receiver>& receiver) const;

  const GlowField* field_ = nullptr;
  std::vector<double> strandCdf_;  // running sum of strand powers
};

}  // namespace glow
