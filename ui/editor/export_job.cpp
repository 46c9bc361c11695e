#include "editor/export_job.h"

#include <chrono>

#include "io/output_path.h"
#include "io/preset.h"
#include "render/denoiser.h"
#include "render/image_output.h"
#include "render/renderer.h"

namespace glow::ui {

ExportJob::~ExportJob() {
  cancel();
  join();
}

void ExportJob::join() {
  if (thread_.joinable()) thread_.join();
}

void ExportJob::cancel() { cancelGeneration_.fetch_add(1); }

std::string ExportJob::takeResult() {
  std::lock_guard lock(mutex_);
  std::string r;
  std::swap(r, result_);
  return r;
}

bool ExportJob::start(std::shared_ptr<const SceneStages> stages, const ExportRequest& request) {
  if (running_.load() || !stages) return false;
  join();
  running_ = true;
  progress_ = 0.0;
  const uint64_t generation = cancelGeneration_.load();
  thread_ = std::thread([this, stages, request, generation] {
    std::string outcome;
    try {
      requireOutputPath(request.path, {".exr"});  // before rendering (io/output_path.h)
      Scene scene = stages->scene;
      scene.render.width = request.width;
      scene.render.height = request.height;
      const Renderer renderer(buildRenderScene(scene, stages->geometry, stages->glow), rendererOptions(scene.render));
      Film film(request.width, request.height);
      const CancelToken cancel{&cancelGeneration_, generation};
      const auto t0 = std::chrono::steady_clock::now();
      for (int s = 0; s < request.samplesPerPixel; ++s) {
        if (!renderer.renderPass(film, 1, cancel).completed) break;
        progress_ = double(s + 1) / request.samplesPerPixel;
      }
      if (cancel.cancelled()) {
        outcome = "export cancelled; nothing was written";
      } else {
        const FilmBuffers buffers = film.resolve();
        DenoisedImage denoised;
        if (request.denoise)
          denoised = denoise(denoiserInput(buffers), scene.render.denoiser);
        ExrOptions exr;
        exr.exposureScale = exposureScale(scene.camera);
        exr.presetJson = presetToText(scene);
        exr.denoised = denoised.rgb;
        writeExr(request.path, buffers, exr);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        outcome = "exported " + request.path + " (" + std::to_string(request.width) + "x" +
                  std::to_string(request.height) + ", " + std::to_string(request.samplesPerPixel) + " spp, " +
                  std::to_string(seconds) + " s)";
      }
    } catch (const std::exception& e) {
      outcome = std::string("export failed: ") + e.what();
    }
    {
      std::lock_guard lock(mutex_);
      result_ = outcome;
    }
    running_ = false;
  });
  return true;
}

}  // namespace glow::ui
