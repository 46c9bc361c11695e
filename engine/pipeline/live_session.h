#pragma once
// The editor's engine side (DESIGN.md "Threading"): a worker thread that owns the StageCache and
// the progressive render. The UI thread only ever calls submit() and reads the latest results;
// none of these calls waits for solving or rendering. Each submit bumps a generation counter that
// the renderer checks between tiles, so an edit abandons the pass in flight at once.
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
};

// The sharpness heat map of one scene state, display-referred RGB.
struct SharpnessImage {
  uint64_t generation = 0;
  int width = 0, height = 0;
  std::vector<float> rgb;
};

// One published image: the film of a finished pass (and its denoised beauty).
struct LiveFrame {
  uint64_t generation = 0;
  bool preview = false;  // the quick low-resolution pass
  int samplesPerPixel = 0;
  double elapsedSeconds = 0.0;    // since the edit that started this accumulation
  double samplesPerSecond = 0.0;  // camera samples over rendering time of this accumulation
  FilmBuffers film;
  std::vector<float> denoised;  // RGB, empty when denoising is off or for the preview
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
