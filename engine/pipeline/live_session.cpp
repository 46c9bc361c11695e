#include "pipeline/live_session.h"

#include <chrono>

#include "pipeline/background_priority.h"
#include "pipeline/scene_glow.h"
#include "pipeline/sharpness_view.h"
#include "render/oidn_denoiser.h"
#include "render/renderer.h"

namespace glow {

namespace {

using Clock = std::chrono::steady_clock;

// The scene at 1/divisor of its resolution: the quick first look after an edit.
Scene previewOf(const Scene& scene, int divisor) {
  Scene s = scene;
  s.render.width = std::max<int64_t>(1, scene.render.width / divisor);
  s.render.height = std::max<int64_t>(1, scene.render.height / divisor);
  return s;
}

}  // namespace

SolveAccuracy estimateSolveAccuracy(const GlowField& field, const std::vector<DischargeSettings>& settings) {
  const auto t0 = Clock::now();
  std::vector<DischargeSettings> converged = settings;
  for (DischargeSettings& s : converged) {
    s.solver.integrator = Integrator::DormandPrince45;
    s.solver.tolerance = 1e-10;
    s.solver.mode = EvaluationMode::Cached;
    s.solver.policy = StabilityPolicy::Default;
  }
  GlowField reference = field;
  reference.resolve(converged);
  SolveAccuracy a;
  a.referenceMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  for (size_t i = 0; i < field.strandCount(); ++i) {
    const double ref = reference.strand(i).power(), got = field.strand(i).power();
    if (ref > 0.0) a.relativeError = std::max(a.relativeError, std::abs(got - ref) / ref);
  }
  a.valid = true;
  return a;
}

LiveSession::LiveSession(LiveSettings settings) : settings_(settings) {
  worker_ = std::thread([this] { runInBackground([this] { run(); }); });
}

LiveSession::~LiveSession() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    generation_.fetch_add(1);  // cancels the pass in flight
  }
  wake_.notify_all();
  worker_.join();
}

uint64_t LiveSession::submit(const Scene& scene) {
  std::lock_guard lock(mutex_);
  pending_ = scene;
  const uint64_t g = generation_.fetch_add(1) + 1;
  status_.submitted = g;
  wake_.notify_all();
  return g;
}

void LiveSession::setSettings(const LiveSettings& settings) {
  std::lock_guard lock(mutex_);
  settings_ = settings;
  wake_.notify_all();
}

std::shared_ptr<const LiveFrame> LiveSession::latestFrame() const {
  std::lock_guard lock(mutex_);
  return frame_;
}

std::shared_ptr<const SceneStages> LiveSession::latestStages() const {
  std::lock_guard lock(mutex_);
  return stages_;
}

std::shared_ptr<const SharpnessImage> LiveSession::latestSharpnessView() const {
  std::lock_guard lock(mutex_);
  return sharpness_;
}

LiveStatus LiveSession::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

void LiveSession::publish(std::shared_ptr<const LiveFrame> frame) {
  std::lock_guard lock(mutex_);
  frame_ = std::move(frame);
}

void LiveSession::run() {
  StageCache cache;
  Denoiser denoiser;
  std::shared_ptr<const SceneStages> stages;
  std::unique_ptr<Film> film;
  std::unique_ptr<Renderer> renderer;
  uint64_t generation = 0;
  Clock::time_point started;
  double renderSeconds = 0.0;
  uint64_t samples = 0;
  int spp = 0;

  for (;;) {
    std::optional<Scene> scene;
    LiveSettings settings;
    {
      std::unique_lock lock(mutex_);
      const auto wantsSharpness = [&] {
        return settings_.sharpnessView && stages && (!sharpness_ || sharpness_->generation != generation);
      };
      wake_.wait(lock, [&] {
        return stop_ || pending_ || (renderer && spp < settings_.maxSamples) || wantsSharpness();
      });
      if (stop_) return;
      settings = settings_;
      if (pending_) {
        scene = std::move(pending_);
        pending_.reset();
        generation = generation_.load();
      }
    }

    if (scene) {
      try {
        // Refused like any other unusable edit, before anything changes.
        requireDenoiser(scene->render.denoiser);
        stages = cache.update(*scene);
      } catch (const GlowError& e) {
        std::lock_guard lock(mutex_);
        status_.error = e.what();
        status_.errorGeneration = generation;
        status_.counters = cache.counters();
        continue;  // keep rendering what was there before
      }
      {
        std::lock_guard lock(mutex_);
        stages_ = stages;
        status_.applied = generation;
        status_.error.clear();
        status_.counters = cache.counters();
        status_.timings = cache.timings();
        status_.converged = false;
      }
      started = Clock::now();
      renderSeconds = 0.0;
      samples = 0;
      spp = 0;
      const RendererOptions options = rendererOptions(scene->render);
      // Quick low-resolution pass first, so the viewport answers an edit at once.
      if (settings.previewDivisor > 1) {
        const Scene small = previewOf(*scene, settings.previewDivisor);
        auto preview = buildRenderScene(small, stages->geometry, stages->glow);
        Renderer quick(preview, options);
        Film quickFilm(preview->width, preview->height);
        const PassResult r = quick.renderPass(quickFilm, 1, CancelToken{&generation_, generation});
        if (r.completed) {
          auto frame = std::make_shared<LiveFrame>();
          frame->generation = generation;
          frame->preview = true;
          frame->samplesPerPixel = 1;
          frame->elapsedSeconds = std::chrono::duration<double>(Clock::now() - started).count();
          frame->film = quickFilm.resolve();
          publish(frame);
        }
      }
      renderer = std::make_unique<Renderer>(stages->render, options);
      film = std::make_unique<Film>(stages->render->width, stages->render->height);
      continue;  // re-check for a newer edit before the first full pass
    }

    if (settings.sharpnessView && stages && (!latestSharpnessView() || latestSharpnessView()->generation != generation)) {
      auto image = std::make_shared<SharpnessImage>();
      image->generation = generation;
      image->width = stages->render->width;
      image->height = stages->render->height;
      image->rgb = renderSharpnessView(*stages, image->width, image->height);
      std::lock_guard lock(mutex_);
      sharpness_ = image;
    }
    if (spp >= settings.maxSamples) continue;

    const auto t0 = Clock::now();
    const PassResult r = renderer->renderPass(*film, settings.samplesPerPass, CancelToken{&generation_, generation});
    if (!r.completed) continue;  // an edit arrived; its scene is pending
    renderSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
    samples += r.samples;
    spp += settings.samplesPerPass;

    auto frame = std::make_shared<LiveFrame>();
    frame->generation = generation;
    frame->samplesPerPixel = spp;
    frame->elapsedSeconds = std::chrono::duration<double>(Clock::now() - started).count();
    frame->samplesPerSecond = renderSeconds > 0.0 ? samples / renderSeconds : 0.0;
    frame->film = film->resolve();
    if (settings.denoise) {
      try {
        frame->denoised = denoiser.denoise(denoiserInput(frame->film), stages->scene.render.denoiser).rgb;
      } catch (const GlowError& e) {  // Open Image Denoise failing at run time: show the raw image
        std::lock_guard lock(mutex_);
        status_.error = e.what();
        status_.errorGeneration = generation;
      }
    }
    publish(frame);
    // After the first full pass, measure the solve against a converged one (once per physics).
    if (status().accuracy.glowVersion != stages->glowVersion) {
      SolveAccuracy a = estimateSolveAccuracy(*stages->glow, strandSettings(*stages->strands, resolveDischarge(stages->scene)));
      a.glowVersion = stages->glowVersion;
      std::lock_guard lock(mutex_);
      status_.accuracy = a;
    }
    if (spp >= settings.maxSamples) {
      std::lock_guard lock(mutex_);
      status_.converged = true;
    }
  }
}

}  // namespace glow
