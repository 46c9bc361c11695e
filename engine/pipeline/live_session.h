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

struct LiveStatus {
  uint64_t submitted = 0;      // newest generation submitted
  uint64_t applied = 0;        // newest generation whose stages are built
  std::string error;           // why the newest submitted scene could not be built ("" if fine)
  uint64_t errorGeneration = 0;
  StageCounters counters;
  StageTimings timings;
  bool converged = false;      // maxSamples reached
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

 private:
  void run();
  void publish(std::shared_ptr<const LiveFrame> frame);

  std::atomic<uint64_t> generation_{0};
  mutable std::mutex mutex_;  // guards everything below; never held while rendering
  std::condition_variable wake_;
  std::optional<Scene> pending_;
  LiveSettings settings_;
  bool stop_ = false;
  std::shared_ptr<const LiveFrame> frame_;
  std::shared_ptr<const SceneStages> stages_;
  LiveStatus status_;
  std::thread worker_;
};

}  // namespace glow
