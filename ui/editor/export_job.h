#pragma once
// Final renders from the editor through the one final-render path (pipeline/final_render.h): an
// EXR with every buffer (and the denoised image) at a chosen resolution and sample count,
// rendered on a background thread with progress and cancel so the window never freezes; or the
// viewport's film as it is, written the same way. The render re-uses the viewport's stages (only
// the film size differs), so exporting builds no BVH and solves no strand.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "pipeline/live_session.h"
#include "pipeline/stage_cache.h"
#include "render/renderer.h"

namespace glow::ui {

struct ExportRequest {
  std::string path = "render.exr";
  int width = 960;
  int height = 540;
  int samplesPerPixel = 256;
  bool denoise = true;
};

// How an export ended: written (perhaps with a warning: the denoiser failed, the rest is in the
// file), cancelled (nothing written) or failed (nothing written).
struct ExportOutcome {
  enum class Kind { Written, WrittenWithWarning, Cancelled, Failed } kind = Kind::Written;
  std::string message;
  bool problem() const { return kind == Kind::WrittenWithWarning || kind == Kind::Failed; }
};

class ExportJob {
 public:
  ~ExportJob();
  // Starts rendering `stages` (its scene at the requested size). False if one is running; a
  // GlowError when the output cannot be written (checked before anything renders).
  bool start(std::shared_ptr<const SceneStages> stages, const ExportRequest& request);
  // Starts writing the viewport's film `frame` (with its denoised image) to `path`.
  bool startFilm(std::shared_ptr<const LiveFrame> frame, const std::string& path);
  void cancel();
  bool running() const { return running_.load(); }
  double progress() const { return progress_.load(); }  // 0..1
  // The outcome of the last finished job (nullopt while none has finished); consumed by the caller.
  std::optional<ExportOutcome> takeResult();

 private:
  void join();
  bool launch(std::function<ExportOutcome(const CancelToken&)> work);
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<double> progress_{0.0};
  std::atomic<uint64_t> cancelGeneration_{0};
  std::mutex mutex_;
  std::optional<ExportOutcome> result_;
};

}  // namespace glow::ui
