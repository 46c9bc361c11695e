// The data flow re-runs only what an edit invalidates (DESIGN.md), and the live session renders
// on its own thread, keeps the last good scene when an edit fails, and never blocks its caller.
#include "pipeline/stage_cache.h"

#include <gtest/gtest.h>

#include <thread>

#include "pipeline/live_session.h"
#include "render/oidn_denoiser.h"

namespace glow {
namespace {

Scene smallScene() {
  Scene s;
  s.render.width = 48;
  s.render.height = 27;
  s.render.max_depth = 2;
  SceneMesh box;
  box.source = ProceduralMesh{ChamferedBoxMesh{}};
  box.strands.count = 30;
  box.strands.length = 0.2;
  s.meshes.push_back(box);
  s.camera.position = {0, 0.5, 3};
  s.camera.target = {0, 0, 0};
  return s;
}

TEST(StageCache, MaterialEditRebuildsOnlyTheRenderScene) {
  StageCache cache;
  Scene scene = smallScene();
  auto first = cache.update(scene);
  const StageCounters before = cache.counters();
  scene.meshes[0].material = ConductorMaterial{};
  auto second = cache.update(scene);
  EXPECT_EQ(cache.counters().strandBuilds, before.strandBuilds);
  EXPECT_EQ(cache.counters().glowSolves, before.glowSolves);
  EXPECT_EQ(cache.counters().meshLoads, before.meshLoads);
  EXPECT_EQ(cache.counters().renderBuilds, before.renderBuilds + 1);
  EXPECT_EQ(second->strands, first->strands);  // the very same strand set, not a copy
  EXPECT_EQ(second->glow, first->glow);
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
  scene.meshes[0].discharge_override = {{"root_width", 2e-3}};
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

// Polls `done` for up to `seconds`; the session runs on its own thread.
template <class F>
bool eventually(F done, double seconds = 60.0) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST(LiveSession, RendersProgressivelyAndKeepsTheLastGoodSceneOnError) {
  LiveSession session(LiveSettings{.previewDivisor = 4, .samplesPerPass = 1, .maxSamples = 8, .denoise = true});
  const Scene scene = smallScene();
  const uint64_t g = session.submit(scene);
  ASSERT_TRUE(eventually([&] {
    auto f = session.latestFrame();
    return f && f->generation == g && !f->preview && f->samplesPerPixel >= 4;
  }));
  auto frame = session.latestFrame();
  EXPECT_EQ(frame->film.width, 48);
  EXPECT_EQ(frame->denoised.size(), 48u * 27u * 3u);

  Scene bad = scene;
  bad.meshes[0].source = MeshFile{"/nonexistent/mesh.obj"};
  const uint64_t gb = session.submit(bad);
  ASSERT_TRUE(eventually([&] { return session.status().errorGeneration == gb; }));
  EXPECT_NE(session.status().error.find("mesh file not found"), std::string::npos) << session.status().error;
  EXPECT_EQ(session.latestStages()->scene.meshes[0].source, scene.meshes[0].source);
  ASSERT_TRUE(eventually([&] { return session.status().converged; }));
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

}  // namespace
}  // namespace glow
