// The data flow re-runs only what an edit invalidates (DESIGN.md), and the live session renders
// on its own thread, keeps the last good scene when an edit fails, and never blocks its caller.
#include "pipeline/stage_cache.h"

#include <gtest/gtest.h>

#include <thread>

#include "pipeline/live_session.h"
#include "render/oidn_denoiser.h"
#include "support/eventually.h"
#include "support/small_box_scene.h"

namespace glow {
namespace {

Scene smallScene() { return test::smallBoxScene(48, 27, 30, 0.2); }

// What each stage ran between two updates.
StageCounters ran(const StageCounters& before, const StageCounters& after) {
  StageCounters d;
  d.meshLoads = after.meshLoads - before.meshLoads;
  d.surfaceBuilds = after.surfaceBuilds - before.surfaceBuilds;
  d.materialBuilds = after.materialBuilds - before.materialBuilds;
  d.viewBuilds = after.viewBuilds - before.viewBuilds;
  d.environmentBuilds = after.environmentBuilds - before.environmentBuilds;
  d.strandBuilds = after.strandBuilds - before.strandBuilds;
  d.glowSolves = after.glowSolves - before.glowSolves;
  d.glowLightBuilds = after.glowLightBuilds - before.glowLightBuilds;
  d.renderBuilds = after.renderBuilds - before.renderBuilds;
  return d;
}

// Runs `edit` on the scene and returns what the update re-ran, checking that every stage whose
// counter did not move is the very same object as before.
template <class Edit>
StageCounters rerunBy(Edit edit) {
  StageCache cache;
  Scene scene = smallScene();
  const auto first = cache.update(scene);
  const StageCounters before = cache.counters();
  edit(scene);
  const auto second = cache.update(scene);
  const StageCounters d = ran(before, cache.counters());
  if (!d.surfaceBuilds) {
    EXPECT_EQ(second->render->surfaces, first->render->surfaces);
  }
  if (!d.materialBuilds) {
    EXPECT_EQ(second->render->materials, first->render->materials);
  }
  if (!d.environmentBuilds) {
    EXPECT_EQ(second->render->environment, first->render->environment);
  }
  if (!d.strandBuilds) {
    EXPECT_EQ(second->strands, first->strands);
  }
  if (!d.glowSolves) {
    EXPECT_EQ(second->glow, first->glow);
  }
  if (!d.glowLightBuilds) {
    EXPECT_EQ(second->render->glow, first->render->glow);
  }
  if (!d.renderBuilds) {
    EXPECT_EQ(second->render, first->render);
  }
  return d;
}

TEST(StageCache, ACameraEditNeverRebuildsTheTriangleBvh) {
  const StageCounters d = rerunBy([](Scene& s) { s.camera.position.x += 0.3; });
  EXPECT_EQ(d.viewBuilds, 1u);
  EXPECT_EQ(d.renderBuilds, 1u);
  EXPECT_EQ(d.surfaceBuilds + d.materialBuilds + d.environmentBuilds + d.strandBuilds + d.glowSolves + d.glowLightBuilds +
                d.meshLoads,
            0u);
}

TEST(StageCache, AMaterialEditRebuildsNoGeometry) {
  const StageCounters d = rerunBy([](Scene& s) { s.meshes[0].material = ConductorMaterial{}; });
  EXPECT_EQ(d.materialBuilds, 1u);
  EXPECT_EQ(d.renderBuilds, 1u);
  EXPECT_EQ(d.surfaceBuilds + d.strandBuilds + d.glowSolves + d.glowLightBuilds + d.meshLoads + d.viewBuilds, 0u);
}

TEST(StageCache, ARenameOrExposureOrFinalSampleCountRebuildsNothing) {
  for (auto edit : {+[](Scene& s) { s.meshes[0].name = "renamed"; }, +[](Scene& s) { s.camera.exposure_ev = 2.5; },
                    +[](Scene& s) { s.render.spp = 4096; }, +[](Scene& s) { s.render.denoise = !s.render.denoise; }}) {
    const StageCounters d = rerunBy(edit);
    EXPECT_EQ(d.renderBuilds + d.viewBuilds + d.surfaceBuilds + d.materialBuilds + d.environmentBuilds + d.strandBuilds +
                  d.glowSolves + d.glowLightBuilds + d.meshLoads,
              0u);
  }
}

TEST(StageCache, AnEnvironmentEditRebuildsOnlyTheEnvironment) {
  const StageCounters d = rerunBy([](Scene& s) { s.environment.studio = true; });
  EXPECT_EQ(d.environmentBuilds, 1u);
  EXPECT_EQ(d.surfaceBuilds + d.materialBuilds + d.strandBuilds + d.glowSolves + d.glowLightBuilds + d.viewBuilds, 0u);
}

TEST(StageCache, ADischargeEditResolvesAndRebuildsTheGlowLightOnly) {
  const StageCounters d = rerunBy([](Scene& s) { s.discharge.alpha0 *= 1.5; });
  EXPECT_EQ(d.glowSolves, 1u);
  EXPECT_EQ(d.glowLightBuilds, 1u);
  EXPECT_EQ(d.surfaceBuilds + d.materialBuilds + d.strandBuilds + d.viewBuilds + d.environmentBuilds + d.meshLoads, 0u);
}

TEST(StageCache, AStrandCountEditResamplesWithoutTouchingTheSurfaces) {
  const StageCounters d = rerunBy([](Scene& s) { s.meshes[0].strands.count = 45; });
  EXPECT_EQ(d.strandBuilds, 1u);
  EXPECT_EQ(d.glowSolves, 1u);
  EXPECT_EQ(d.surfaceBuilds + d.materialBuilds + d.viewBuilds + d.meshLoads, 0u);
}

TEST(StageCache, AMeshTransformRebuildsTheBvhAndTheStrandsButReadsNoMesh) {
  const StageCounters d = rerunBy([](Scene& s) { s.meshes[0].transform.translate.x += 0.1; });
  EXPECT_EQ(d.surfaceBuilds, 1u);
  EXPECT_EQ(d.strandBuilds, 1u);
  EXPECT_EQ(d.meshLoads + d.materialBuilds + d.viewBuilds, 0u);
}

TEST(StageCache, EveryStageOutputEqualsAFreshBuild) {
  // The cached path and a one-shot build of the edited scene agree: same strands, same power.
  StageCache cache;
  Scene scene = smallScene();
  cache.update(scene);
  scene.discharge.alpha0 *= 1.5;
  scene.camera.position.y += 0.2;
  const auto cached = cache.update(scene);
  StageCache fresh;
  const auto built = fresh.update(scene);
  ASSERT_EQ(cached->strands->strands.size(), built->strands->strands.size());
  for (size_t i = 0; i < built->strands->strands.size(); ++i)
    EXPECT_EQ(cached->strands->strands[i].curve, built->strands->strands[i].curve);
  EXPECT_EQ(cached->glow->totalPower(), built->glow->totalPower());
}

TEST(StageCache, StrandEditResamplesAndResolvesButKeepsTheMesh) {
  StageCache cache;
  Scene scene = smallScene();
  cache.update(scene);
  const StageCounters before = cache.counters();
  scene.meshes[0].strands.end_jitter = 0.3;
  auto after = cache.update(scene);
  EXPECT_EQ(cache.counters().meshLoads, before.meshLoads);
  EXPECT_EQ(cache.counters().strandBuilds, before.strandBuilds + 1);
  EXPECT_EQ(cache.counters().glowSolves, before.glowSolves + 1);
  EXPECT_EQ(after->strands->strands.size(), 30u);
}

TEST(StageCache, DischargeEditResolvesWithoutResampling) {
  StageCache cache;
  Scene scene = smallScene();
  auto first = cache.update(scene);
  const StageCounters before = cache.counters();
  scene.meshes[0].discharge_override.rootWidth = 2e-3;
  auto second = cache.update(scene);
  EXPECT_EQ(cache.counters().strandBuilds, before.strandBuilds);
  EXPECT_EQ(cache.counters().glowSolves, before.glowSolves + 1);
  EXPECT_EQ(second->strands, first->strands);
  EXPECT_NE(second->glow, first->glow);
}

TEST(StageCache, AFailedUpdateKeepsThePreviousStages) {
  StageCache cache;
  Scene scene = smallScene();
  auto good = cache.update(scene);
  Scene bad = scene;
  bad.meshes[0].source = MeshFile{"/nonexistent/mesh.obj"};
  EXPECT_THROW(cache.update(bad), GlowError);
  scene.meshes[0].material = ConductorMaterial{};
  auto next = cache.update(scene);
  EXPECT_EQ(next->strands, good->strands);  // still cached from the good scene
}

using test::eventually;

TEST(LiveSession, RendersProgressivelyAndKeepsTheLastGoodSceneOnError) {
  LiveSession session(LiveSettings{.previewDivisor = 4, .samplesPerPass = 1, .maxSamples = 8, .denoise = true});
  const Scene scene = smallScene();
  const uint64_t g = session.submit(scene);
  ASSERT_TRUE(eventually([&] {
    auto f = session.latestFrame();
    return f && f->generation == g && !f->preview && f->samplesPerPixel >= 4;
  }));
  auto frame = session.latestFrame();
  EXPECT_EQ(frame->film->width, 48);
  ASSERT_TRUE(frame->denoised);
  EXPECT_EQ(frame->denoised->size(), 48u * 27u * 3u);

  Scene bad = scene;
  bad.meshes[0].source = MeshFile{"/nonexistent/mesh.obj"};
  const uint64_t gb = session.submit(bad);
  ASSERT_TRUE(eventually([&] { return session.status().errorGeneration == gb; }));
  EXPECT_NE(session.status().error.find("mesh file not found"), std::string::npos) << session.status().error;
  EXPECT_EQ(session.latestStages()->scene.meshes[0].source, scene.meshes[0].source);
  ASSERT_TRUE(eventually([&] { return session.status().converged; }));
}

// The newest full-resolution frame of generation `g`, waiting for it.
std::shared_ptr<const LiveFrame> fullFrameOf(const LiveSession& session, uint64_t g, int spp = 1) {
  std::shared_ptr<const LiveFrame> f;
  const bool arrived = eventually([&] {
    f = session.latestFrame();
    return f && f->generation == g && !f->preview && f->samplesPerPixel >= spp;
  });
  return arrived ? f : nullptr;
}

TEST(LiveSession, AnExposureOrRenameKeepsAccumulatingTheSameImage) {
  LiveSession session(LiveSettings{.previewDivisor = 4, .samplesPerPass = 1, .maxSamples = 64, .denoise = false});
  Scene scene = smallScene();
  const uint64_t g1 = session.submit(scene);
  const auto first = fullFrameOf(session, g1, 2);
  ASSERT_TRUE(first);
  const uint64_t restarts = session.status().restarts;
  scene.camera.exposure_ev = 3.0;
  scene.meshes[0].name = "renamed";
  const uint64_t g2 = session.submit(scene);
  // The image on screen is published under the new generation at once, without a new pass...
  const auto relabelled = fullFrameOf(session, g2);
  ASSERT_TRUE(relabelled);
  EXPECT_EQ(relabelled->accumulation, first->accumulation);
  EXPECT_GE(relabelled->samplesPerPixel, first->samplesPerPixel);
  EXPECT_EQ(session.status().restarts, restarts) << "a display-only edit restarted the render";
  EXPECT_EQ(session.latestStages()->scene.meshes[0].name, "renamed");
  // ... and accumulation goes on from where it was.
  const auto later = fullFrameOf(session, g2, first->samplesPerPixel + 2);
  ASSERT_TRUE(later);
  EXPECT_EQ(later->accumulation, first->accumulation);
}

TEST(LiveSession, ACameraEditRestartsFromAPreviewWithoutRebuildingTheBvh) {
  LiveSession session(LiveSettings{.previewDivisor = 4, .samplesPerPass = 1, .maxSamples = 64, .denoise = false});
  Scene scene = smallScene();
  const uint64_t g1 = session.submit(scene);
  const auto first = fullFrameOf(session, g1, 2);
  ASSERT_TRUE(first);
  const StageCounters before = session.status().counters;
  const uint64_t restarts = session.status().restarts;
  scene.camera.position.x += 0.4;
  const uint64_t g2 = session.submit(scene);
  const auto f = fullFrameOf(session, g2);
  ASSERT_TRUE(f);
  EXPECT_GT(f->accumulation, first->accumulation) << "accumulation did not start again";
  EXPECT_EQ(session.status().restarts, restarts + 1);
  EXPECT_EQ(session.status().counters.surfaceBuilds, before.surfaceBuilds);
  EXPECT_EQ(session.status().counters.strandBuilds, before.strandBuilds);
}

TEST(LiveSession, APausedSessionRendersNoNewPasses) {
  LiveSettings settings{.previewDivisor = 1, .samplesPerPass = 1, .maxSamples = 1000, .denoise = false};
  LiveSession session(settings);
  const uint64_t g = session.submit(smallScene());
  ASSERT_TRUE(fullFrameOf(session, g, 1));
  settings.paused = true;
  session.setSettings(settings);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a pass in flight may end
  const int held = session.latestFrame()->samplesPerPixel;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(session.latestFrame()->samplesPerPixel, held);
  settings.paused = false;
  session.setSettings(settings);
  EXPECT_TRUE(fullFrameOf(session, g, held + 1));
}

// Choosing Open Image Denoise in a build without it is refused like any unusable edit.
TEST(LiveSession, RefusesADenoiserThisBuildDoesNotHave) {
  if (openImageDenoiseAvailable()) {
    EXPECT_NO_THROW(requireDenoiser(DenoiserKind::OpenImageDenoise));
    return;
  }
  LiveSession session(LiveSettings{.previewDivisor = 4, .samplesPerPass = 1, .maxSamples = 2, .denoise = true});
  const Scene scene = smallScene();
  const uint64_t g = session.submit(scene);
  ASSERT_TRUE(eventually([&] { return session.status().applied == g; }));
  Scene oidn = scene;
  oidn.render.denoiser = DenoiserKind::OpenImageDenoise;
  const uint64_t go = session.submit(oidn);
  ASSERT_TRUE(eventually([&] { return session.status().errorGeneration == go; }));
  EXPECT_NE(session.status().error.find("no Open Image Denoise"), std::string::npos) << session.status().error;
  EXPECT_EQ(session.latestStages()->scene.render.denoiser, DenoiserKind::Builtin);
}

// LiveSettings::featureView: with neither the denoiser nor a feature buffer on screen, the film's
// features are the first surface's (no level-set trace, IntegratorSettings::glowSurfaceFeatures);
// showing a feature buffer restarts the accumulation with the glow's level set in them, also
// after the render has converged; hiding it again restarts nothing.
TEST(LiveSession, TheGlowsLevelSetIsTracedOnlyForTheDenoiserOrAFeatureView) {
  LiveSettings settings{.previewDivisor = 1, .samplesPerPass = 1, .maxSamples = 4, .denoise = false};
  LiveSession session(settings);
  const uint64_t g = session.submit(smallScene());
  const auto plain = fullFrameOf(session, g, 4);  // converged: the worker waits
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->film->albedo, plain->film->surfaceAlbedo);
  EXPECT_EQ(plain->film->normal, plain->film->surfaceNormal);
  EXPECT_EQ(plain->film->depth, plain->film->surfaceDepth);
  const uint64_t restarts = session.status().restarts;
  settings.featureView = true;
  session.setSettings(settings);
  std::shared_ptr<const LiveFrame> traced;
  ASSERT_TRUE(eventually([&] {
    traced = session.latestFrame();
    return traced->accumulation > plain->accumulation && traced->samplesPerPixel == 4;
  }));
  EXPECT_EQ(session.status().restarts, restarts + 1);
  size_t glowPixels = 0;  // where camera rays enter the glow before any surface: its depth
  for (size_t i = 0; i < traced->film->depth.size(); ++i) glowPixels += traced->film->depth[i] < traced->film->surfaceDepth[i];
  EXPECT_GT(glowPixels, 0u);
  EXPECT_EQ(traced->film->beauty, plain->film->beauty) << "the level set changed the radiance";
  settings.featureView = false;
  settings.maxSamples = 6;
  session.setSettings(settings);
  const auto later = fullFrameOf(session, g, 6);
  ASSERT_TRUE(later);
  EXPECT_EQ(later->accumulation, traced->accumulation);
  EXPECT_EQ(session.status().restarts, restarts + 1);
}

}  // namespace
}  // namespace glow
