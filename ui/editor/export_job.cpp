#include "editor/export_job.h"

#include "io/atomic_file.h"
#include "pipeline/final_render.h"

namespace glow::ui {

namespace {

// What the user reads when an export ends; a denoiser failure is said, the file still written.
ExportOutcome exported(const std::string& path, const FinalRender& image) {
  std::string m = "exported " + path + " (" + std::to_string(image.film.width) + "x" + std::to_string(image.film.height) +
                  ", " + std::to_string(image.spp) + " spp, " + std::to_string(image.seconds) + " s)";
  if (image.denoiseError.empty()) return {ExportOutcome::Kind::Written, m};
  return {ExportOutcome::Kind::WrittenWithWarning, m + " without the denoised image: " + image.denoiseError};
}

}  // namespace

ExportJob::~ExportJob() {
  cancel();
  join();
}

void ExportJob::join() {
  if (thread_.joinable()) thread_.join();
}

void ExportJob::cancel() { cancelGeneration_.fetch_add(1); }

std::optional<ExportOutcome> ExportJob::takeResult() {
  std::lock_guard lock(mutex_);
  std::optional<ExportOutcome> r;
  std::swap(r, result_);
  return r;
}

bool ExportJob::launch(std::function<ExportOutcome(const CancelToken&)> work) {
  if (running_.load()) return false;
  join();
  running_ = true;
  progress_ = 0.0;
  const CancelToken cancel{&cancelGeneration_, cancelGeneration_.load()};
  thread_ = std::thread([this, work = std::move(work), cancel] {
    ExportOutcome outcome;
    try {
      outcome = work(cancel);
    } catch (const std::exception& e) {
      outcome = {ExportOutcome::Kind::Failed, std::string("export failed: ") + e.what()};
    } catch (...) {
      outcome = {ExportOutcome::Kind::Failed, "export failed: an unknown exception"};
    }
    {
      std::lock_guard lock(mutex_);
      result_ = outcome;
    }
    running_ = false;
  });
  return true;
}


bool ExportJob::start(std::shared_ptr<const SceneStages> stages, const ExportRequest& request) {
  if (!stages) return false;
  checkOutputWritable(request.path, {".exr"});  // the output rules of `glow render`, before rendering
  return launch([this, stages, request](const CancelToken& cancel) -> ExportOutcome {
    Scene scene = stages->scene;
    scene.render.width = request.width;
    scene.render.height = request.height;
    const RenderScene& view = *stages->render;
    const auto sized = assembleRenderScene(scene.camera, request.width, request.height, view.surfaces, view.materials,
                                           view.environment, view.glow);
    FinalRenderRequest settings;
    settings.spp = request.samplesPerPixel;
    settings.denoise = request.denoise;
    settings.denoiser = scene.render.denoiser;
    settings.cancel = cancel;
    settings.progress = [this](const FinalRenderProgress& p) { progress_ = p.fraction; };
    const FinalRender image = renderFinal(Renderer(sized, rendererOptions(scene.render)), settings);
    if (image.cancelled) return {ExportOutcome::Kind::Cancelled, "export cancelled; nothing was written"};
    writeFinalExr(request.path, image, scene);
    return exported(request.path, image);
  });
}

bool ExportJob::startFilm(std::shared_ptr<const LiveFrame> frame, const std::string& path) {
  if (!frame || frame->preview || !frame->film || !frame->stages) return false;
  checkOutputWritable(path, {".exr"});
  return launch([frame, path](const CancelToken&) -> ExportOutcome {
    FinalRender image;
    image.film = *frame->film;
    image.frameWidth = image.film.width;
    image.frameHeight = image.film.height;
    image.region = {0, 0, image.film.width, image.film.height};
    if (frame->denoised) {
      image.denoised = *frame->denoised;
      image.denoisedWith = frame->stages->scene.render.denoiser;
    }
    image.spp = frame->samplesPerPixel;
    image.seconds = frame->elapsedSeconds;
    image.rejected = frame->rejectedSamples;
    writeFinalExr(path, image, frame->stages->scene);
    return exported(path, image);
  });
}

}  // namespace glow::ui
