#include "render/path_tracer.h"

#include <algorithm>

#include "render/frame.h"
#include "render/sampling.h"

namespace glow {

namespace {

// The random numbers of one scattering vertex, drawn up front in a fixed order so each
// dimension slot always feeds the same decision (better stratification than drawing on demand).
struct VertexSamples {
  Vec2 environment;
  double lobe;
  Vec2 direction;
  double roulette;
};

VertexSamples drawVertexSamples(Sampler& sampler) {
  VertexSamples s;
  s.environment = sampler.get2D();
  s.lobe = sampler.get1D();
  s.direction = sampler.get2D();
  s.roulette = sampler.get1D();
  return s;
}

// A scattering vertex: the surface hit with its BSDF in the local shading frame.
struct Vertex {
  const SurfaceHit& hit;
  const Bsdf& bsdf;
  Frame frame;
  Vec3 wo;  // local
};

bool usesLightSampling(LightStrategy s) { return s != LightStrategy::BsdfOnly; }

// Next-event estimation of the environment: L_e(wi) f |cos| V / p_light(wi), MIS-weighted
// against the BSDF's density for the same direction.
Rgb sampleEnvironmentLight(const RenderScene& scene, const Vertex& v, const Vec2& u, LightStrategy strategy) {
  const auto ls = sampleEnvironment(scene.environment, u);
  if (!ls) return Rgb(0.0);
  const Vec3 wi = v.frame.toLocal(ls->wi);
  const Rgb f = evalBsdf(v.bsdf, v.wo, wi) * std::abs(wi.z);
  if (isBlack(f) || isBlack(ls->radiance)) return Rgb(0.0);
  if (scene.surfaces->occluded(spawnRay(v.hit.position, v.hit.geometricNormal, ls->wi))) return Rgb(0.0);
  const double weight = strategy == LightStrategy::Mis ? powerHeuristic(ls->pdf, pdfBsdf(v.bsdf, v.wo, wi)) : 1.0;
  return f * ls->radiance * (weight / ls->pdf);
}

// How much of the emission found by a BSDF-sampled ray counts: all of it after a specular
// bounce (no light sampling could have found it), else the MIS weight of BSDF sampling.
double bsdfRayWeight(LightStrategy strategy, bool afterSpecular, double bsdfPdf, double lightPdf) {
  if (afterSpecular) return 1.0;
  switch (strategy) {
    case LightStrategy::Mis: return powerHeuristic(bsdfPdf, lightPdf);
    case LightStrategy::LightOnly: return 0.0;
    case LightStrategy::BsdfOnly: return 1.0;
  }
  return 1.0;
}

}  // namespace

PixelSample tracePath(const RenderScene& scene, const Ray& cameraRay, Sampler& sampler,
                      const IntegratorSettings& settings) {
  PixelSample out;
  Rgb L(0.0), beta(1.0);
  Ray ray = cameraRay;
  bool afterSpecular = true;  // the camera "bounce" is specular: it sees emission at full weight
  double bsdfPdf = 0.0;

  for (int depth = 0;; ++depth) {
    const std::optional<SurfaceHit> hit = scene.surfaces->intersect(ray);
    if (!hit) {
      const Rgb Le = evalEnvironment(scene.environment, ray.direction);
      if (!isBlack(Le)) {
        const double w = bsdfRayWeight(settings.lightStrategy, afterSpecular, bsdfPdf,
                                       pdfEnvironment(scene.environment, ray.direction));
        L += beta * Le * w;
      }
      break;
    }
    const Bsdf& bsdf = scene.bsdfs[hit->mesh];
    if (depth == 0) {
      out.albedo = bsdfAlbedo(bsdf);
      out.normal = hit->shadingNormal;
      out.depth = hit->t;
    }
    if (depth >= settings.maxDepth) break;

    const Frame frame = Frame::fromZ(hit->shadingNormal);
    const Vertex v{*hit, bsdf, frame, frame.toLocal(-ray.direction)};
    const VertexSamples u = drawVertexSamples(sampler);

    if (!isSpecular(bsdf) && usesLightSampling(settings.lightStrategy))
      L += beta * sampleEnvironmentLight(scene, v, u.environment, settings.lightStrategy);

    const std::optional<BsdfSample> bs = sampleBsdf(bsdf, v.wo, u.lobe, u.direction);
    if (!bs || isBlack(bs->f) || !(bs->pdf > 0.0)) break;
    beta *= bs->f * (std::abs(bs->wi.z) / bs->pdf);
    afterSpecular = bs->specular;
    bsdfPdf = bs->pdf;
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
