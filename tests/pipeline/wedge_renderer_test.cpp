// A wedge redoes only what a point changes (pipeline/wedge_renderer.h, the stage cache under
// it), and what it reuses never changes a result: a point renders the same bit for bit whatever
// was rendered before it, which is what lets shards of a wedge equal the unsharded wedge.
#include "pipeline/wedge_renderer.h"

#include <gtest/gtest.h>

#include "pipeline/stage_cache.h"
#include "support/small_box_scene.h"

namespace glow {
namespace {

Scene smallGlowScene() {
  Scene s = test::smallBoxScene(40, 24, 40, 0.3);
  s.discharge.ionization = IonizationSource::Direct;  // alpha0 as given (default.json's too)
  s.discharge.intensityScale = 3e-11;
  return s;
}

FinalRenderRequest samples(int64_t spp) {
  FinalRenderRequest r;
  r.spp = spp;
  return r;
}

bool sameFilm(const FilmBuffers& a, const FilmBuffers& b) {
  return a.beauty == b.beauty && a.albedo == b.albedo && a.normal == b.normal && a.depth == b.depth &&
         a.variance == b.variance && a.emission == b.emission && a.sampleCount == b.sampleCount;
}

TEST(WedgeRenderer, DischargePointsShareStrandsAndTheBvh) {
  WedgeRenderer wedge;
  Scene scene = smallGlowScene();
  for (double alpha0 : {20.0, 60.0, 120.0, 240.0}) {
    scene.discharge.alpha0 = alpha0;
    const WedgePointRender r = wedge.render(scene, samples(1));
    EXPECT_FALSE(r.reused.glow);
    EXPECT_GT(r.solve.totalPower, 0.0);
  }
  EXPECT_EQ(wedge.counters().meshLoads, 1u);
  EXPECT_EQ(wedge.counters().strandBuilds, 1u);
  EXPECT_EQ(wedge.counters().surfaceBuilds, 1u);
  EXPECT_EQ(wedge.counters().glowSolves, 4u);
}

TEST(WedgeRenderer, CameraPointsShareTheSolveAndExposurePointsTheFilm) {
  WedgeRenderer wedge;
  Scene scene = smallGlowScene();
  const WedgePointRender first = wedge.render(scene, samples(2));
  scene.camera.fov_deg = 30.0;
  const WedgePointRender zoomed = wedge.render(scene, samples(2));
  EXPECT_TRUE(zoomed.reused.glow);
  EXPECT_TRUE(zoomed.reused.surfaces);
  EXPECT_FALSE(zoomed.reused.film);
  EXPECT_FALSE(sameFilm(first.render.film, zoomed.render.film));
  scene.camera.exposure_ev = 2.0;
  const WedgePointRender brighter = wedge.render(scene, samples(2));
  EXPECT_TRUE(brighter.reused.film);
  EXPECT_TRUE(sameFilm(brighter.render.film, zoomed.render.film));  // the EXR writer applies the exposure
  EXPECT_EQ(wedge.counters().glowSolves, 1u);
  // Back to earlier physics after a different solve: the solve is still in the cache's history.
  scene.discharge.alpha0 = 50.0;
  wedge.render(scene, samples(1));
  scene.discharge.alpha0 = smallGlowScene().discharge.alpha0;
  EXPECT_TRUE(wedge.render(scene, samples(1)).reused.glow);
  EXPECT_EQ(wedge.counters().glowSolves, 2u);
}

TEST(WedgeRenderer, APointRendersTheSameWhateverCameBeforeIt) {
  Scene a = smallGlowScene(), b = smallGlowScene();
  a.discharge.alpha0 = 40.0;
  b.discharge.alpha0 = 90.0;
  b.camera.fov_deg = 35.0;
  WedgeRenderer afterA;
  afterA.render(a, samples(2));
  const WedgePointRender bAfterA = afterA.render(b, samples(2));
  EXPECT_TRUE(bAfterA.reused.strands);  // b's solve started from a's strands
  WedgeRenderer alone;
  const WedgePointRender bAlone = alone.render(b, samples(2));
  EXPECT_TRUE(sameFilm(bAfterA.render.film, bAlone.render.film));
  EXPECT_EQ(bAfterA.solve.totalPower, bAlone.solve.totalPower);
}

TEST(StageCache, DischargeAndMaterialEditsKeepTheBvh) {
  StageCache cache;
  Scene scene = smallGlowScene();
  auto first = cache.update(scene);
  scene.discharge.alpha0 = 77.0;
  auto second = cache.update(scene);
  scene.meshes[0].material = ConductorMaterial{};
  auto third = cache.update(scene);
  EXPECT_EQ(cache.counters().surfaceBuilds, 1u);
  EXPECT_EQ(second->render->surfaces, first->render->surfaces);
  EXPECT_EQ(third->render->surfaces, first->render->surfaces);
  scene.meshes[0].transform.translate = {0.1, 0, 0};
  auto moved = cache.update(scene);
  EXPECT_EQ(cache.counters().surfaceBuilds, 2u);
  EXPECT_NE(moved->render->surfaces, first->render->surfaces);
}

}  // namespace
}  // namespace glow
