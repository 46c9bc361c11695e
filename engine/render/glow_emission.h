#pragma once
// Next-event estimation of the glow (MODEL.md section 4): points drawn by emitted power, and the
// density with which they are drawn. A strand is chosen by its total power P_i / P, the arc
// length s by the strand's power CDF, then (r, phi) from the truncated Gaussian cross-section;
// the density in volume measure is
//     p_N,i(x) = (P_i / P) p(s) p(r, phi) / J,   J = 1 - offset . dT/ds
// (the tube is thicker on the outer side of a bend). The solved GlowField says what the glow
// is; this says how the renderer samples it, beside the glow light that uses it.
#include <cstddef>
#include <vector>

#include "discharge/glow_field.h"

namespace glow {

// A point drawn by emitted power. With `emission` the selected strand's emission at `position`,
// emission / pdf is an unbiased estimate of the glow's total emission integral (one strand per
// sample, chosen with probability P_i / P).
struct EmissionSample {
  Vec3 position{0.0};
  Vec3 emission{0.0};  // RGB emission of strand `strand` at `position` [W/m^3, renderer units]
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

  // Strand by total power (uStrand), s by its power CDF (uArc), then r and the angle from the
  // truncated Gaussian cross-section (uDisc). pdf = 0 when the glow emits nothing.
  EmissionSample sample(double uStrand, double uArc, const Vec2& uDisc) const;

  // The density with which sample() proposes x from strand `strand`, selection probability
  // included: the EmissionSample::pdf of that strand's points.
  double strandPdf(size_t strand, const Vec3& x) const;
  // strand's emission and strandPdf at x from one closest-point query (a BSDF-sampled ray's
  // line-integral sample needs both for its MIS weight).
  struct EmissionAndPdf {
    Vec3 emission{0.0};
    double pdf = 0.0;
  };
  EmissionAndPdf strandEmissionAndPdf(size_t strand, const Vec3& x) const;
  double selectionProbability(size_t strand) const;

 private:
  double pdfAt(size_t strand, const CurvePoint& p, const Vec3& x) const;

  const GlowField* field_ = nullptr;
  std::vector<double> strandCdf_;  // running sum of strand powers
};

}  // namespace glow
