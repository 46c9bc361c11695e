#include "pipeline/live_session.h"

#include <chrono>

#include "discharge/solve_trade.h"
#include "pipeline/background_priority.h"
#include "pipeline/scene_glow.h"
#include "pipeline/sharpness_view.h"
#include "render/oidn_denoiser.h"
#include "render/renderer.h"

namespace glow {

namespace {

using Clock = std::chrono::steady_clock;

// The exception in flight as a message for the status line.
std::string describeCurrentException() {
  try {
    throw;
  } catch (const GlowError& e) {
    return e.what();
  } catch (const std::bad_alloc&) {
    return "out of memory (GLOW_MEMORY_LIMIT allows more than this machine can give)";
  } catch (const std::exception& e) {
    return std::string("internal error: ") + e.what();
  } catch (...) {
    return "internal error: an unknown exception";
  }
}

}  // namespace

SolveAccuracy estimateSolveAccuracy(const GlowField& field, const std::vector<DischargeSettings>& settings) {
  const auto t0 = Clock::now();
  std::vector<DischargeSettings> converged = settings;
  for (DischargeSettings& s : converged) s.solver = convergedSolver(s.solver);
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
    cancel_.fetch_add(1);  // stops the pass in flight
  }
  wake_.notify_all();
  worker_.join();
}

uint64_t LiveSession::submit(const Scene& scene) {
  std::lock_guard lock(mutex_);
  pending_ = scene;
  const uint64_t g = generation_.fetch_add(1) + 1;
  cancel_.fetch_add(1);
  status_.submitted = g;
  wake_.notify_all();
  return g;
}

void LiveSession::setSettings(const LiveSettings& settings) {
  std::lock_guard lock(mutex_);
  if (settings.paused && !settings_.paused) cancel_.fetch_add(1);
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
  // Whatever escapes one step of the loop (a render pass, the denoiser, the sharpness view) is
  // reported like a failed edit and the loop goes on: the worker thread never dies (issue 19).
  for (;;) {
    try {
      runLoop();
      return;
    } catch (...) {
      std::lock_guard lock(mutex_);
      status_.error = describeCurrentException();
      status_.errorGeneration = generation_.load();
      // A fresh start: the next submit rebuilds every stage.
    }
  }
}

namespace {
// The viewport's pilot, a final render's from 16 spp on (adaptivePilotSamples), whatever maxSamples
// is: so the image after n passes does not depend on when maxSamples was set.
constexpr uint32_t kViewportPilotSamples = 4;
}  // namespace

void LiveSession::runLoop() {
  StageCache cache;
  Denoiser denoiser;
  std::shared_ptr<const SceneStages> stages;
  std::unique_ptr<Film> film;
  // Adaptive sampling (RendererOptions::adaptive): the plan, made once the pilot is done for the
  // main average maxSamples leaves, made again from the same pilot when maxSamples changes (a count
  // that reads only the pilot keeps the estimate unbiased, whichever plan chose it).
  std::optional<SamplePlan> plan;
  std::unique_ptr<Renderer> renderer;
  std::shared_ptr<const LiveFrame> last;  // the newest frame of this accumulation
  uint64_t generation = 0;
  Clock::time_point started;
  double renderSeconds = 0.0;
  uint64_t samples = 0;
  int spp = 0;

  // The render leaves the glow's level set out, and the denoiser or a feature view wants it.
  auto needsLevelSet = [&](const LiveSettings& s) {
    return renderer && stages && (s.denoise || s.featureView) && !renderer->options().integrator.glowSurfaceFeatures;
  };
  // Called with mutex_ held.
  auto hasWork = [&] {
    const bool wantsSharpness = settings_.sharpnessView && stages && (!sharpness_ || sharpness_->generation != generation);
    return wantsSharpness || needsLevelSet(settings_) || (renderer && spp < settings_.maxSamples && !settings_.paused);
  };

  for (;;) {
    std::optional<Scene> scene;
    LiveSettings settings;
    uint64_t cancelAt = 0;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_ || hasWork(); });
      if (stop_) return;
      settings = settings_;
      cancelAt = cancel_.load();
      if (pending_) {
        scene = std::move(pending_);
        pending_.reset();
        generation = generation_.load();
      }
    }
    const CancelToken cancel{&cancel_, cancelAt};
    // The denoiser or a feature view turned on while the render leaves the level set out: the
    // same scene again, which restarts with it (LiveSettings::featureView).
    const bool features = settings.denoise || settings.featureView;
    if (!scene && needsLevelSet(settings)) scene = stages->scene;

    if (scene) {
      std::shared_ptr<const SceneStages> next;
      std::unique_ptr<Film> nextFilm;  // only for an edit that restarts the accumulation
      RendererOptions options = rendererOptions(scene->render);
      options.integrator.glowSurfaceFeatures = features;
      // Turning the level set off is no reason to start again: the film keeps tracing it until
      // something else restarts the accumulation.
      RendererOptions kept = options;
      if (renderer && renderer->options().integrator.glowSurfaceFeatures) kept.integrator.glowSurfaceFeatures = true;
      bool restart = false;
      try {
        // Refused like any other unusable edit, before anything changes; the film too (its size
        // against the memory budget, and its allocation), so a refused resolution keeps the last image.
        requireDenoiser(scene->render.denoiser);
        next = cache.update(*scene);
        restart = !renderer || renderer->scenePointer() != next->render || !(renderer->options() == kept);
        // A film of the same size is cleared when the restart is certain, not allocated again.
        const bool sameSize = film && film->width() == next->render->width && film->height() == next->render->height;
        if (restart && !sameSize) nextFilm = std::make_unique<Film>(next->render->width, next->render->height);
      } catch (...) {
        // Anything a stage throws (a GlowError, std::bad_alloc, a library's exception) is this
        // edit's pipeline error: the UI shows it and undoes the edit; the worker lives on.
        std::lock_guard lock(mutex_);
        status_.error = describeCurrentException();
        status_.errorGeneration = generation;
        status_.counters = cache.counters();
        continue;  // keep rendering what was there before
      }
      stages = next;
      {
        std::lock_guard lock(mutex_);
        stages_ = stages;
        status_.applied = generation;
        status_.error.clear();
        status_.counters = cache.counters();
        status_.timings = cache.timings();
        if (restart) {
          status_.converged = false;
          ++status_.restarts;
        }
        if (!restart && last) {
          // Nothing the render reads changed: the image on screen is already this scene's.
          auto relabelled = std::make_shared<LiveFrame>(*last);
          relabelled->generation = generation;
          relabelled->stages = stages;
          frame_ = last = relabelled;
        }
      }
      if (!restart) continue;
      started = Clock::now();
      renderSeconds = 0.0;
      samples = 0;
      spp = 0;
      last.reset();
      const uint64_t accumulation = status().restarts;
      // Quick low-resolution pass first (Blender's pixel-size start), so the viewport answers an
      // edit at once. It shares every stage with the full-resolution scene but the camera.
      if (settings.previewDivisor > 1) {
        const RenderScene& full = *stages->render;
        const auto small = assembleRenderScene(
            stages->scene.camera, std::max(1, full.width / settings.previewDivisor),
            std::max(1, full.height / settings.previewDivisor), full.surfaces, full.materials, full.environment, full.glow);
        Renderer quick(small, options);
        Film quickFilm(small->width, small->height);
        const PassResult r = quick.renderPass(quickFilm, 1, cancel);
        if (r.completed) {
          auto frame = std::make_shared<LiveFrame>();
          frame->generation = generation;
          frame->accumulation = accumulation;
          frame->preview = true;
          frame->samplesPerPixel = 1;
          frame->elapsedSeconds = std::chrono::duration<double>(Clock::now() - started).count();
          frame->film = std::make_shared<const FilmBuffers>(quickFilm.resolve());
          frame->stages = stages;
          publish(frame);
        }
      }
      renderer = std::make_unique<Renderer>(stages->render, options);
      if (nextFilm) film = std::move(nextFilm);
      else film->clear();
      plan.reset();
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
    if (!renderer || spp >= settings.maxSamples || settings.paused) continue;

    const auto t0 = Clock::now();
    // To a target count, so a pass an edit interrupted is finished, not repeated, when the edit
    // turns out not to change the render.
    int target = spp + settings.samplesPerPass;
    PassResult r;
    // Adaptive as a final render of maxSamples is: its pilot pass by pass, then its plan's
    // fractions, a pass's worth of the average at a time.
    const uint32_t pilot = renderer->options().adaptive ? kViewportPilotSamples : 0;
    const bool firstPass = spp == 0;
    if (pilot == 0) {
      r = renderer->renderPassTo(*film, static_cast<uint32_t>(target), cancel);
    } else if (spp < static_cast<int64_t>(pilot)) {
      target = std::min<int>(target, static_cast<int>(pilot));
      r = renderer->renderPilotTo(*film, static_cast<uint32_t>(target), cancel);
    } else {
      const int64_t mainAverage = std::clamp<int64_t>(settings.maxSamples - pilot, 1, kMaxPlanAverageSamples);
      if (!plan || plan->mainAverage != mainAverage) plan = planSamples(*film, static_cast<uint32_t>(mainAverage));
      r = renderer->renderPlanTo(*film, *plan, static_cast<double>(target - pilot) / mainAverage, cancel);
    }
    renderSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
    samples += r.samples;
    if (!r.completed) continue;  // an edit or a pause arrived
    // Passes, not samples: an adaptive pass gives each pixel its share of the pass's average (the
    // Sample Count buffer says how many), and maxSamples counts passes alike.
    spp = target;

    auto frame = std::make_shared<LiveFrame>();
    frame->generation = generation;
    frame->accumulation = status().restarts;
    frame->samplesPerPixel = spp;
    frame->elapsedSeconds = std::chrono::duration<double>(Clock::now() - started).count();
    frame->samplesPerSecond = renderSeconds > 0.0 ? samples / renderSeconds : 0.0;
    frame->rejectedSamples = film->rejectedSamples();
    auto buffers = std::make_shared<const FilmBuffers>(film->resolve());
    frame->film = buffers;
    frame->stages = stages;
    if (settings.denoise && firstPass) {
      // The first full-resolution pass of an edit goes on screen before it is denoised: the
      // viewport shows the beauty until the denoised image follows.
      std::lock_guard lock(mutex_);
      frame_ = last = std::make_shared<LiveFrame>(*frame);
    }
    if (settings.denoise) {
      try {
        frame->denoised = std::make_shared<const std::vector<float>>(
            denoiser.denoise(denoiserInput(*buffers), stages->scene.render.denoiser).rgb);
      } catch (...) {  // Open Image Denoise failing at run time: show the raw image
        std::lock_guard lock(mutex_);
        status_.error = describeCurrentException();
        status_.errorGeneration = generation;
      }
    }
    {
      std::lock_guard lock(mutex_);
      frame_ = last = frame;
    }
    // After the first full pass, measure the solve against a converged one (once per physics).
    if (status().accuracy.glowVersion != stages->versions.glow) {
      SolveAccuracy a = estimateSolveAccuracy(*stages->glow, strandSettings(*stages->strands, resolveDischarge(stages->scene)));
      a.glowVersion = stages->versions.glow;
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
