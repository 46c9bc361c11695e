#pragma once
// The editor's engine side (DESIGN.md "Threading"): a worker thread that owns the StageCache and
// the progressive render. The UI thread only ever calls submit() and reads the latest results;
// none of these calls waits for solving or rendering. Each submit stops the pass in flight at
// the next tile; the worker then brings the stages up to date and restarts accumulation only
// when the render scene (or the renderer's options) changed. An edit no stage reads (a name, the
// exposure, the final render's sample count) finishes the interrupted pass and goes on
// accumulating the same image, published again under the new generation.
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "pipeline/stage_cache.h"
#include "render/denoiser.h"
#include "render/film.h"

namespace glow {

struct LiveSettings {
  int previewDivisor = 4;    // the first pass after an edit renders at 1/divisor resolution
  int samplesPerPass = 1;    // full-resolution passes add this many samples per pixel
  int64_t maxSamples = 4096; // accumulation stops here
  bool denoise = true;       // denoise every published full-resolution pass
  bool sharpnessView = false; // also render the sharpness heat map (pipeline/sharpness_view.h)
  // The viewport shows a feature buffer (albedo, normal, depth). With it or the denoiser the
  // render traces the glow's level set into them (IntegratorSettings::glowSurfaceFeatures);
  // turning either on restarts the accumulation, so no film mixes samples with and without.
  bool featureView = false;
  bool paused = false;        // no new passes (while the editor draws its drag proxy); setting it stops the pass in flight
};

// The sharpness heat map of one scene state, display-referred RGB.
struct SharpnessImage {
  uint64_t generation = 0;
  int width = 0, height = 0;
  std::vector<float> rgb;
};

// One published image: the film of a finished pass (and its denoised beauty). The buffers are
// shared, so publishing the same image under a newer generation copies nothing.
struct LiveFrame {
  uint64_t generation = 0;    // the newest scene this image is the render of
  uint64_t accumulation = 0;  // which restart of the accumulation it belongs to (LiveStatus::restarts)
  bool preview = false;       // the quick low-resolution pass
  int samplesPerPixel = 0;  // passes x their size (adaptive: pixels hold more where noisy, Sample Count)
  double elapsedSeconds = 0.0;    // since the edit that started this accumulation
  double samplesPerSecond = 0.0;  // camera samples over rendering time of this accumulation
  uint64_t rejectedSamples = 0;   // NaN or infinite samples counted as black (Film::rejectedSamples)
  std::shared_ptr<const FilmBuffers> film;
  std::shared_ptr<const std::vector<float>> denoised;  // RGB; empty when denoising is off or for the preview
  std::shared_ptr<const SceneStages> stages;  // what it is a render of (for export: the scene and metadata)
};

// How far the chosen integrator and step count are from a converged solve of the same strands
// (Dormand-Prince at tolerance 1e-10), measured on each strand's total emitted power: the
// speed-versus-accuracy trade the editor shows next to the solver controls.
struct SolveAccuracy {
  bool valid = false;
  double relativeError = 0.0;  // max over strands of |P - P_ref| / P_ref (strands with P_ref > 0)
  double referenceMs = 0.0;    // time of the converged solve
  uint64_t glowVersion = 0;
};
SolveAccuracy estimateSolveAccuracy(const GlowField& field, const std::vector<DischargeSettings>& settings);

struct LiveStatus {
  uint64_t submitted = 0;      // newest generation submitted
  uint64_t applied = 0;        // newest generation whose stages are built
  std::string error;           // why the newest submitted scene could not be built ("" if fine)
  uint64_t errorGeneration = 0;
  StageCounters counters;
  StageTimings timings;
  bool converged = false;      // maxSamples reached
  uint64_t restarts = 0;       // accumulations started (the first render counts one)
  SolveAccuracy accuracy;
};

class LiveSession {
 public:
  explicit LiveSession(LiveSettings settings = {});
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  // Hands a new scene to the worker; returns its generation. Never blocks on rendering.
  uint64_t submit(const Scene& scene);
  void setSettings(const LiveSettings& settings);

  std::shared_ptr<const LiveFrame> latestFrame() const;
  // The stages of the newest scene that built (strands, glow field, ... for overlays, export).
  std::shared_ptr<const SceneStages> latestStages() const;
  LiveStatus status() const;
  std::shared_ptr<const SharpnessImage> latestSharpnessView() const;

 private:
  void run();
  void runLoop();
  void publish(std::shared_ptr<const LiveFrame> frame);

  std::atomic<uint64_t> generation_{0};
  std::atomic<uint64_t> cancel_{0};  // bumped to stop the pass in flight (an edit, a pause)
  mutable std::mutex mutex_;  // guards everything below; never held while rendering
  std::condition_variable wake_;
  std::optional<Scene> pending_;
  LiveSettings settings_;
  bool stop_ = false;
  std::shared_ptr<const LiveFrame> frame_;
  std::shared_ptr<const SceneStages> stages_;
  std::shared_ptr<const SharpnessImage> sharpness_;
  LiveStatus status_;
  std::thread worker_;
};

}  // namespace glow
