#include "render/path_tracer.h"

#include <algorithm>

#include "render/fresnel.h"
#include "render/frame.h"
#include "render/glow_level_set.h"
#include "render/sampling.h"

namespace glow {

namespace {

// The random numbers of one scattering vertex, drawn up front in a fixed order so each
// dimension slot always feeds the same decision (better stratification than drawing on demand).
struct VertexSamples {
  Vec2 environment{0.0};
  Vec2 glowStrandArc{0.0};  // strand by power, s by the power CDF
  Vec2 glowDisc{0.0};       // r and the angle in the Gaussian cross-section
  double lobe = 0.0;
  Vec2 direction{0.0};
  double roulette = 0.0;
  double line = 0.0;  // the line integral of the ray leaving this vertex
};

// The glow's numbers are only drawn when the scene has a glow (the order stays fixed per scene).
VertexSamples drawVertexSamples(Sampler& sampler, bool glow) {
  VertexSamples s;
  s.environment = sampler.get2D();
  if (glow) {
    s.glowStrandArc = sampler.get2D();
    s.glowDisc = sampler.get2D();
  }
  s.lobe = sampler.get1D();
  s.direction = sampler.get2D();
  s.roulette = sampler.get1D();
  if (glow) s.line = sampler.get1D();
  return s;
}

// A scattering vertex: the surface hit with its BSDF in the local shading frame.
struct Vertex {
  const SurfaceHit& hit;
  const Bsdf& bsdf;
  Frame frame;
  Vec3 wo;  // local
  // The point as a receiver of light: its normal on the side the path arrived from, the side a
  // non-transmitting BSDF reflects to.
  Receiver receiver() const { return {hit.position, wo.z >= 0.0 ? hit.shadingNormal : -hit.shadingNormal}; }
};

// How the previous vertex chose the current ray: what the emission found along it is weighted by.
struct LastScatter {
  bool specular = true;  // the camera counts as specular: it sees emission at full weight
  double pdf = 0.0;      // solid-angle density of the sampled direction
  bool lightSampled = false;  // the vertex that chose the ray did next-event estimation
  // A specular chain that refracted through glass since the last light-sampled vertex: its
  // emission was already counted by that vertex's transmissive shadow rays.
  bool behindGlass = false;
  Receiver from;  // the surface point it left, for the MIS weights of the glow it finds
};

bool isDielectric(const Bsdf& b) { return std::holds_alternative<DielectricBsdf>(b); }

// What reaches `ray`'s origin from its end point: zero when a surface blocks the segment, else
// the product of the Fresnel transmissions (and tints) of the dielectric interfaces it crosses
// when transmissive shadows are on. `crossedGlass` tells whether any was crossed.
Rgb shadowTransmittance(const RenderScene& scene, Ray ray, bool transmissive, bool& crossedGlass) {
  crossedGlass = false;
  if (!transmissive) return scene.surfaces->occluded(ray) ? Rgb(0.0) : Rgb(1.0);
  Rgb T(1.0);
  for (int crossing = 0; crossing < 16; ++crossing) {
    const std::optional<SurfaceHit> hit = scene.surfaces->intersect(ray);
    if (!hit) return T;
    const Bsdf& bsdf = scene.bsdf(hit->mesh);
    if (!isDielectric(bsdf)) return Rgb(0.0);
    const DielectricBsdf& glass = std::get<DielectricBsdf>(bsdf);
    const double cosTheta = glm::dot(ray.direction, hit->geometricNormal);
    T *= (1.0 - frDielectric(-cosTheta, glass.eta)) * glass.tint;
    crossedGlass = true;
    const Ray next = spawnRay(hit->position, hit->geometricNormal, ray.direction);
    ray.tMax -= glm::length(next.origin - ray.origin);
    ray.origin = next.origin;
    if (!(ray.tMax > 0.0) || isBlack(T)) return T;
  }
  return Rgb(0.0);
}

bool usesLightSampling(LightStrategy s) { return s != LightStrategy::BsdfOnly; }

// How much of the emission found by a BSDF-sampled ray counts: all of it after a specular
// bounce (no light sampling could have found it), else the MIS weight of BSDF sampling.
double bsdfRayWeight(LightStrategy strategy, const LastScatter& last, double lightPdf) {
  if (last.behindGlass) return 0.0;
  if (last.specular) return 1.0;
  switch (strategy) {
    case LightStrategy::Mis: return powerHeuristic(last.pdf, lightPdf);
    case LightStrategy::LightOnly: return 0.0;
    case LightStrategy::BsdfOnly: return 1.0;
  }
  return 1.0;
}

// Next-event estimation of the environment: L_e(wi) f |cos| V / p_light(wi), MIS-weighted
// against the BSDF's density for the same direction.
Rgb sampleEnvironmentLight(const RenderScene& scene, const Vertex& v, const Vec2& u, const IntegratorSettings& settings) {
  const auto ls = sampleEnvironment(*scene.environment, u);
  if (!ls) return Rgb(0.0);
  const Vec3 wi = v.frame.toLocal(ls->wi);
  const Rgb f = evalBsdf(v.bsdf, v.wo, wi) * std::abs(wi.z);
  if (isBlack(f) || isBlack(ls->radiance)) return Rgb(0.0);
  bool crossedGlass = false;
  const Rgb T = shadowTransmittance(scene, spawnRay(v.hit.position, v.hit.geometricNormal, ls->wi),
                                    settings.transmissiveShadows, crossedGlass);
  if (isBlack(T)) return Rgb(0.0);
  // Through glass no BSDF-sampled ray reaches the light in a straight line: no MIS partner.
  const double weight = settings.lightStrategy == LightStrategy::Mis && !crossedGlass
                            ? powerHeuristic(ls->pdf, pdfBsdf(v.bsdf, v.wo, wi))
                            : 1.0;
  return T * f * ls->radiance * (weight / ls->pdf);
}

// Next-event estimation of the glow (glow_light.h): a point x by emitted power, a shadow ray,
// f |cos| e(x) / (|x - o|^2 p(x)), MIS-weighted against the BSDF strategy's volume density.
Rgb sampleGlowLight(const RenderScene& scene, const Vertex& v, const VertexSamples& u, const IntegratorSettings& settings) {
  const GlowLight& glow = *scene.glow;
  const auto es = glow.sampleEmission(u.glowStrandArc, u.glowDisc, v.receiver());
  if (!es) return Rgb(0.0);
  // The ray BSDF sampling would have traced towards x starts at the same offset origin.
  const Vec3 origin = offsetRayOrigin(v.hit.position, v.hit.geometricNormal, es->position - v.hit.position);
  const Vec3 toX = es->position - origin;
  const double distance = glm::length(toX);
  if (!(distance > 0.0)) return Rgb(0.0);
  const Vec3 dir = toX / distance;
  const Vec3 wi = v.frame.toLocal(dir);
  const Rgb f = evalBsdf(v.bsdf, v.wo, wi) * std::abs(wi.z);
  if (isBlack(f)) return Rgb(0.0);
  bool crossedGlass = false;
  const Rgb T = shadowTransmittance(scene, Ray{origin, dir, distance * (1.0 - 1e-7)}, settings.transmissiveShadows,
                                    crossedGlass);
  if (isBlack(T)) return Rgb(0.0);
  const Rgb emission = glow.emissionOf(*es);  // only now: many points drawn are not seen
  if (isBlack(emission) || !isFinite(emission)) return Rgb(0.0);
  const double weight = settings.lightStrategy == LightStrategy::Mis && !crossedGlass
                            ? glow.lightSampleWeight(*es, Ray{origin, dir, kInfinity}, distance, pdfBsdf(v.bsdf, v.wo, wi))
                            : 1.0;
  return T * f * emission * (weight / (distance * distance * es->pdf));
}

// Whether the glow's emission along the ray counts: not behind glass (the transmissive shadows
// counted it), and not for a BSDF-sampled ray when only light sampling reaches the glow.
bool seesGlowAlongRay(const LastScatter& last, LightStrategy strategy) {
  return !last.behindGlass && (last.specular || strategy != LightStrategy::LightOnly);
}

// The glow's emission along the ray of `crossings`, weighted as the ray was chosen; for a ray
// that sees it (seesGlowAlongRay).
Rgb glowAlongRay(const RenderScene& scene, const RayCrossings& crossings, double u, const LastScatter& last,
                 LightStrategy strategy) {
  if (last.specular || strategy == LightStrategy::BsdfOnly) return scene.glow->lineIntegral(crossings, u);
  return scene.glow->lineIntegral(crossings, u, ScatteredRay{last.pdf, last.from});
}

// The first hit's feature buffers (MODEL.md section 4): the glow's level set where the camera
// ray enters an active region before any surface (when `glowSurface`; `crossings` then holds the
// camera ray's glow crossings), else the surface's albedo and normal; and the first surface's,
// looking through the glow (PixelSample::surfaceAlbedo and the rest).
void recordFeatures(const RenderScene& scene, const RayCrossings& crossings, const std::optional<SurfaceHit>& hit,
                    bool glowSurface, PixelSample& out) {
  if (hit) {
    out.surfaceAlbedo = bsdfAlbedo(scene.bsdf(hit->mesh));
    out.surfaceNormal = hit->shadingNormal;
    out.surfaceDepth = hit->t;
  }
  if (scene.glow && glowSurface) {
    if (const auto g = traceActiveRegion(*scene.glow, crossings)) {
      out.albedo = Rgb(0.0);
      out.normal = g->normal;
      out.depth = g->t;
      return;
    }
  }
  out.albedo = out.surfaceAlbedo;
  out.normal = out.surfaceNormal;
  out.depth = out.surfaceDepth;
}

}  // namespace

PixelSample tracePath(const RenderScene& scene, const Ray& cameraRay, Sampler& sampler,
                      const IntegratorSettings& settings) {
  PixelSample out;
  Rgb L(0.0), beta(1.0);
  Ray ray = cameraRay;
  LastScatter last;
  // Until the path reaches a non-specular vertex, what it finds is emission seen directly or
  // through mirrors and glass (PixelSample::emission); after it, scattered light.
  bool seenDirectly = true;
  auto add = [&](const Rgb& c) {
    L += c;
    if (seenDirectly) out.emission += c;
  };
  double lineU = scene.glow ? sampler.get1D() : 0.0;
  thread_local RayCrossings crossings;
  const LightStrategy strategy = settings.lightStrategy;

  for (int depth = 0;; ++depth) {
    const std::optional<SurfaceHit> hit = scene.surfaces->intersect(ray);
    const double tEnd = hit ? hit->t : kInfinity;
    if (scene.glow) {
      // One glow query per ray, shared by its line integral and the camera ray's level set.
      const bool alongRay = seesGlowAlongRay(last, strategy);
      if (alongRay || (depth == 0 && settings.glowSurfaceFeatures)) crossings.find(scene.glow->accel(), ray, tEnd);
      if (alongRay) add(beta * glowAlongRay(scene, crossings, lineU, last, strategy));
    }
    if (depth == 0) recordFeatures(scene, crossings, hit, settings.glowSurfaceFeatures, out);
    if (!hit) {
      const Rgb Le = evalEnvironment(*scene.environment, ray.direction);
      if (!isBlack(Le)) add(beta * Le * bsdfRayWeight(strategy, last, pdfEnvironment(*scene.environment, ray.direction)));
      break;
    }
    if (depth >= settings.maxDepth) break;

    const Bsdf& bsdf = scene.bsdf(hit->mesh);
    const Frame frame = Frame::fromZ(hit->shadingNormal);
    const Vertex v{*hit, bsdf, frame, frame.toLocal(-ray.direction)};
    const VertexSamples u = drawVertexSamples(sampler, scene.glow != nullptr);

    if (!isSpecular(bsdf)) seenDirectly = false;
    const bool lightSampled = !isSpecular(bsdf) && usesLightSampling(strategy);
    if (lightSampled) {
      L += beta * sampleEnvironmentLight(scene, v, u.environment, settings);
      if (scene.glow) L += beta * sampleGlowLight(scene, v, u, settings);
    }

    const std::optional<BsdfSample> bs = sampleBsdf(bsdf, v.wo, u.lobe, u.direction);
    if (!bs || isBlack(bs->f) || !(bs->pdf > 0.0)) break;
    beta *= bs->f * (std::abs(bs->wi.z) / bs->pdf);
    // Transmissive shadows stand in for the specular chains through glass that follow a
    // light-sampled vertex: once such a chain refracts, what it finds is left out until the next
    // non-specular vertex. (The chains with internal reflections are left out too: the caustics
    // a unidirectional tracer finds only as fireflies, off in production renderers by default.)
    const bool refracted = bs->specular && isDielectric(bsdf) && v.wo.z * bs->wi.z < 0.0;
    const bool behindGlass = settings.transmissiveShadows && bs->specular &&
                             ((last.lightSampled && refracted) || last.behindGlass);
    last = LastScatter{bs->specular, bs->pdf, lightSampled, behindGlass, v.receiver()};
    lineU = u.line;
    ray = spawnRay(hit->position, hit->geometricNormal, frame.toWorld(bs->wi));

    // Russian roulette (pbrt-v4 section 13.4.4): continue with probability min(1, max beta),
    // and divide by it, so the estimate stays unbiased.
    if (depth + 1 >= settings.rouletteDepth) {
      const double survive = std::min(1.0, maxComponent(beta));
      if (u.roulette >= survive) break;
      beta /= survive;
    }
  }
  out.radiance = L;
  return out;
}

}  // namespace glow
