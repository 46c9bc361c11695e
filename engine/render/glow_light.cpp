#include "render/glow_light.h"

#include <cmath>

#include "render/sampling.h"

namespace glow {

namespace {

// Cranley-Patterson rotation by the golden ratio: the k-th crossing of a ray gets its own
// uniform number from one sampler dimension, each still uniform on [0, 1).
double rotated(double u, size_t k) {
  const double v = u + 0.6180339887498949 * static_cast<double>(k);
  return v - std::floor(v);
}

}  // namespace

GlowLight::GlowLight(std::shared_ptr<const GlowField> field)
    : field_(std::move(field)), accel_(*field_), sampler_(*field_) {}

Rgb GlowLight::crossingEstimate(const RayCrossings& crossings, size_t k, std::span<const SegmentCrossing> sameStrand,
                                double u, const std::optional<ScatteredRay>& scattered) const {
  const Ray& ray = crossings.ray();
  const double tEnd = crossings.tEnd();
  const SegmentCrossing& c = crossings.crossings()[k];
  // A ray that will be MIS-weighted samples the whole crossing, so its density does not depend
  // on where the ray ends (light sampling cannot know that); points past the end count zero.
  // Camera and specular rays clip to the end so no sample is wasted behind the surface.
  const double t1 = scattered ? c.t1 : std::min(c.t1, tEnd);
  if (!(t1 > c.t0)) return Rgb(0.0);
  // Only rays that are not MIS-weighted sample just their own pieces (glow_line_sampler.h).
  const CrossingDensity density =
      segmentLineDensity(*field_, crossings, k, scattered ? std::span<const SegmentCrossing>() : sameStrand, t1);
  if (density.empty()) return Rgb(0.0);
  const double t = density.sample(u);
  if (t > tEnd || !ownsPoint(c, sameStrand, t)) return Rgb(0.0);
  const double pdf = density.pdf(t);
  if (!(pdf > 0.0)) return Rgb(0.0);
  const Vec3 x = ray.at(t);
  if (!accel_.mayEmit(c.strand, x)) return Rgb(0.0);
  if (!scattered || !(t > 0.0)) return field_->strandEmission(c.strand, x) / pdf;
  const GlowEmissionSampler::EmissionAndPdf point = sampler_.strandEmissionAndPdf(c.strand, x, scattered->from);
  if (isBlack(point.emission)) return Rgb(0.0);
  return point.emission * (powerHeuristic(scattered->bsdfPdf * pdf / (t * t), point.pdf) / pdf);
}

Rgb GlowLight::lineIntegral(const Ray& ray, double tEnd, double u, const std::optional<ScatteredRay>& scattered) const {
  thread_local RayCrossings crossings;
  crossings.find(accel_, ray, tEnd);
  return lineIntegral(crossings, u, scattered);
}

Rgb GlowLight::lineIntegral(const RayCrossings& crossings, double u, const std::optional<ScatteredRay>& scattered) const {
  const std::span<const SegmentCrossing> all = crossings.crossings();
  Rgb sum(0.0);
  // Crossings come sorted by strand: estimate each strand's group with its ownership rule.
  for (size_t begin = 0, end = 0; begin < all.size(); begin = end) {
    while (end < all.size() && all[end].strand == all[begin].strand) ++end;
    const std::span<const SegmentCrossing> sameStrand = all.subspan(begin, end - begin);
    for (size_t k = begin; k < end; ++k) sum += crossingEstimate(crossings, k, sameStrand, rotated(u, k), scattered);
  }
  return sum;
}

std::optional<EmissionSample> GlowLight::sampleEmission(const Vec2& u0, const Vec2& u1,
                                                        const std::optional<Receiver>& receiver) const {
  if (!emits()) return std::nullopt;
  EmissionSample s = sampler_.sample(u0.x, u0.y, u1, receiver);
  if (!(s.pdf > 0.0)) return std::nullopt;
  return s;
}

double GlowLight::lightSampleWeight(const EmissionSample& sample, const Ray& ray, double t, double bsdfPdf) const {
  const double linePdf = lineSamplingPdf(*field_, accel_, static_cast<uint32_t>(sample.strand), ray, t);
  return powerHeuristic(sample.pdf, bsdfPdf * linePdf / (t * t));
}

}  // namespace glow
