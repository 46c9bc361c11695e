#pragma once
// The glow as a light source of the path tracer (MODEL.md section 4): the volume emission e(x)
// of the GlowField (radiance per unit length, isotropic, optically thin so nothing absorbs it),
// reached two ways:
//
//  * along a ray, the line integral  I = integral_0^tEnd e(o + t d) dt,  estimated per segment
//    crossing with one sample from the line sampler (glow_line_sampler.h);
//  * from a surface point p, next-event estimation: a point x drawn by emitted power (strand by
//    power, s by the power CDF, r from the Gaussian: render/glow_emission.h), a shadow ray,
//    and the change of measure d omega dt = dV / |x - p|^2:
//        L_direct ~ f(wo, wi) |cos theta_i| e_i(x) V(p, x) / (|x - p|^2 p_i(x)).
//
// Combining both for the light a surface receives (multiple importance sampling, Veach 1997
// section 9.2) needs one measure: volume. The integrand is a sum of one term per strand i
// (overlapping strands add, MODEL.md section 2), and each term has two strategies: the BSDF
// reaches x = p + t wi with density
//     p_B(x) = p_bsdf(wi) p_line,i(t | wi) / t^2      (p_line,i: strand i's line sampler),
// light sampling proposes x as a point of strand i with density
//     p_N,i(x) = (P_i / P) p(s | y) p(r) / J = GlowEmissionSampler::strandPdf(i, x, receiver y)
// (= EmissionSample::pdf; s is drawn toward the receiving surface point y, glow_emission.h).
// Both sides weight a point of term i with the power heuristic of (p_N,i, p_B), so the two
// weights of every term sum to one and the combination is unbiased; each estimator divides by
// the density of what it actually sampled.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "discharge/glow_field.h"
#include "render/glow_accel.h"
#include "render/glow_emission.h"
#include "render/glow_line_sampler.h"
#include "render/rgb.h"

namespace glow {

// A ray a BSDF chose at a surface point: its solid-angle density and where it left from (the
// receiver light sampling aimed from there), what the MIS weights of its glow need.
struct ScatteredRay {
  double bsdfPdf = 0.0;
  Receiver from;
};

class GlowLight {
 public:
  explicit GlowLight(std::shared_ptr<const GlowField> field);

  const GlowField& field() const { return *field_; }
  const GlowAccel& accel() const { return accel_; }
  const GlowEmissionSampler& sampler() const { return sampler_; }
  bool emits() const { return field_->totalPower() > 0.0; }

  // Estimate of the line integral of emission along `ray` over [0, tEnd], one uniform number
  // `u` for all crossings (rotated per crossing). For a `scattered` ray (one a BSDF chose), every
  // sample is MIS-weighted against light sampling from the surface it left.
  Rgb lineIntegral(const Ray& ray, double tEnd, double u, const std::optional<ScatteredRay>& scattered = std::nullopt) const;
  // The same over the crossings already found for a ray and its end (RayCrossings::find).
  Rgb lineIntegral(const RayCrossings& crossings, double u, const std::optional<ScatteredRay>& scattered = std::nullopt) const;

  // A point on the glow for next-event estimation from `receiver`: where it is and the density
  // p_i(x) it was drawn with (volume measure), its emission from emissionOf once the point is
  // seen; nullopt when the glow emits nothing.
  std::optional<EmissionSample> sampleEmission(const Vec2& u0, const Vec2& u1,
                                               const std::optional<Receiver>& receiver = std::nullopt) const;
  Rgb emissionOf(const EmissionSample& point) const { return sampler_.emissionOf(point); }

  // The MIS weight of a light-sampled point at distance t along `ray` (the ray the BSDF would
  // have traced towards it), given the BSDF's solid-angle density for that direction.
  double lightSampleWeight(const EmissionSample& sample, const Ray& ray, double t, double bsdfPdf) const;

 private:
  Rgb crossingEstimate(const RayCrossings& crossings, size_t k, std::span<const SegmentCrossing> sameStrand, double u,
                       const std::optional<ScatteredRay>& scattered) const;

  std::shared_ptr<const GlowField> field_;
  GlowAccel accel_;
  GlowEmissionSampler sampler_;
};

}  // namespace glow
