#pragma once
// Final renders from the editor: an EXR with every buffer (and the denoised image) at a chosen
// resolution and sample count, rendered on a background thread with progress and cancel so the
// window never freezes.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "pipeline/stage_cache.h"

namespace glow::ui {

struct ExportRequest {
  std::string path = "render.exr";
  int width = 960;
  int height = 540;
  int samplesPerPixel = 256;
  bool denoise = true;
};

class ExportJob {
 public:
  ~ExportJob();
  // Starts rendering `stages` (its scene at the requested size). False if one is running; a
  // GlowError when the output cannot be written (checked before anything renders).
  bool start(std::shared_ptr<const SceneStages> stages, const ExportRequest& request);
  void cancel();
  bool running() const { return running_.load(); }
  double progress() const { return progress_.load(); }  // 0..1
  // The outcome of the last finished job ("" while none has finished); consumed by the caller.
  std::string takeResult();

 private:
  void join();
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<double> progress_{0.0};
  std::atomic<uint64_t> cancelGeneration_{0};
  std::mutex mutex_;
  std::string result_;
};

}  // namespace glow::ui
