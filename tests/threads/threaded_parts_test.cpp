// The threaded parts, exercised the way the editor and the command line use them: the live
// session's worker under a stream of edits with readers on other threads, a failing stage, the
// renderer's tile-parallel passes stopped by a deadline or a signal flag, and the editor's
// background export. They run in every build, and under ThreadSanitizer in CI
// (docs/testing.md "ThreadSanitizer"), which is what they are for.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "editor/export_job.h"
#include "pipeline/live_session.h"
#include "render/renderer.h"
#include "support/eventually.h"
#include "support/test_paths.h"
#include "support/small_box_scene.h"

namespace glow {
namespace {

using namespace std::chrono_literals;

// A small box scene `width` pixels wide (named for this file: the TSan build compiles it in one
// unity batch with stage_cache_test.cpp, which has its own small scene).
Scene threadedScene(int width = 32) { return test::smallBoxScene(width, 18, 12, 0.2); }

// Under ThreadSanitizer the work runs several times slower: five minutes.
template <class F>
bool eventuallyUnderTsan(F done) {
  return test::eventually(done, 300.0);
}

TEST(Threads, LiveSessionUnderRapidEditsWithReadersOnOtherThreads) {
  LiveSession session(LiveSettings{.previewDivisor = 2, .samplesPerPass = 1, .maxSamples = 3, .denoise = true});
  std::atomic<bool> stop{false};
  std::atomic<uint64_t> framesSeen{0};
  // Two readers, as the UI thread and a screenshot would read: every frame is whole.
  auto reader = [&] {
    while (!stop.load()) {
      if (const auto f = session.latestFrame()) {
        if (f->film->beauty.size() != size_t(f->film->width) * f->film->height * 3) ADD_FAILURE() << "a torn frame";
        ++framesSeen;
      }
      const LiveStatus status = session.status();
      if (const auto stages = session.latestStages()) (void)stages->strands->strands.size();
      (void)status;
      std::this_thread::sleep_for(1ms);
    }
  };
  std::thread a(reader), b(reader);
  uint64_t last = 0;
  for (int i = 0; i < 25; ++i) {
    Scene s = threadedScene(16 + 2 * (i % 5));
    s.discharge.alpha0 = 20.0 + i;
    last = session.submit(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(i % 3 * 4));
  }
  EXPECT_TRUE(eventuallyUnderTsan([&] {
    const auto f = session.latestFrame();
    return f && f->generation == last && !f->preview && session.status().converged;
  }));
  stop = true;
  a.join();
  b.join();
  EXPECT_GT(framesSeen.load(), 0u);
  EXPECT_EQ(session.latestFrame()->film->width, 16 + 2 * (24 % 5));
}

TEST(Threads, LiveSessionReportsAFailingStageAndRendersTheNextEdit) {
  test::TempDir dir;
  std::filesystem::create_symlink("b.obj", dir.file("a.obj"));
  std::filesystem::create_symlink("a.obj", dir.file("b.obj"));
  LiveSession session(LiveSettings{.previewDivisor = 1, .samplesPerPass = 1, .maxSamples = 2, .denoise = false});
  Scene bad = threadedScene();
  bad.meshes[0].source = MeshFile{dir.file("a.obj")};
  const uint64_t g = session.submit(bad);
  ASSERT_TRUE(eventuallyUnderTsan([&] { return session.status().errorGeneration == g; }));
  EXPECT_NE(session.status().error.find("Too many levels of symbolic links"), std::string::npos) << session.status().error;
  const uint64_t good = session.submit(threadedScene());
  EXPECT_TRUE(eventuallyUnderTsan([&] {
    const auto f = session.latestFrame();
    return f && f->generation == good && f->samplesPerPixel >= 2;
  }));
}

TEST(Threads, ARenderPassStopsWithinATileOnADeadlineOrASignalFlag) {
  StageCache cache;
  const auto stages = cache.update(threadedScene(256));
  const Renderer renderer(stages->render, rendererOptions(stages->scene.render));
  Film film(stages->render->width, stages->render->height);
  CancelToken late;
  late.deadline = std::chrono::steady_clock::now();
  EXPECT_FALSE(renderer.renderPass(film, 64, late).completed);
  std::atomic<int> signal{0};
  CancelToken flag;
  flag.interrupt = &signal;
  std::thread raise([&] {
    std::this_thread::sleep_for(20ms);
    signal = 15;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const PassResult r = renderer.renderPass(film, 4096, flag);
  raise.join();
  EXPECT_FALSE(r.completed);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 30s);
  EXPECT_TRUE(renderer.renderPass(film, 1).completed);
}

TEST(Threads, TheEditorsExportRendersCancelsAndRefusesAnUnwritableOutput) {
  test::TempDir dir;
  StageCache cache;
  const auto stages = cache.update(threadedScene());
  ui::ExportJob job;
  ui::ExportRequest request;
  request.path = dir.file("out.exr");
  request.width = 32;
  request.height = 18;
  request.samplesPerPixel = 3;
  request.denoise = true;
  ASSERT_TRUE(job.start(stages, request));
  while (job.running()) (void)job.progress();
  const auto written = job.takeResult();
  ASSERT_TRUE(written);
  EXPECT_EQ(written->kind, ui::ExportOutcome::Kind::Written);
  EXPECT_NE(written->message.find("exported"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(request.path));

  request.samplesPerPixel = 1 << 20;
  request.path = dir.file("cancelled.exr");
  ASSERT_TRUE(job.start(stages, request));
  std::this_thread::sleep_for(30ms);
  job.cancel();
  EXPECT_TRUE(eventuallyUnderTsan([&] { return !job.running(); }));
  const auto cancelled = job.takeResult();
  ASSERT_TRUE(cancelled);
  EXPECT_EQ(cancelled->kind, ui::ExportOutcome::Kind::Cancelled);
  EXPECT_FALSE(std::filesystem::exists(request.path));

  request.path = dir.file("missing/out.exr");
  EXPECT_THROW(job.start(stages, request), GlowError);
  EXPECT_FALSE(job.running());
}

}  // namespace
}  // namespace glow
