// glow render PRESET: progressive path tracing of a preset to an EXR (+ PNG), headless
// (MODEL.md section 4, issue 4). Thin: parse, build the render scene, run passes, report, write.
#include <tbb/global_control.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "common/cli_values.h"
#include "number_options.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "io/preset.h"
#include "pipeline/final_render.h"
#include "pipeline/stage_cache.h"
#include "render/oidn_denoiser.h"

namespace glow::cli {

namespace {

struct RenderOptions {
  std::string preset, out, png;
  std::optional<int64_t> spp;
  std::optional<double> seconds;
  std::string resolution;  // WxH
  std::optional<int> threads;
  std::optional<uint64_t> seed;
  bool linearPng = false;
  bool denoise = false;
  std::string denoiser;  // "builtin" or "oidn"; empty: the preset's render.denoiser
};

// The output rules (issue 14): the format from the extension, and both outputs checked before
// any rendering, so a bad name or an unwritable folder is said at once, not after hours.
enum class ImageFormat { Exr, Png };

ImageFormat formatOf(const std::string& path, const char* option) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".exr") return ImageFormat::Exr;
  if (ext == ".png") return ImageFormat::Png;
  failPath(path, std::string(option) +
                     ": the format comes from the extension: .exr (every buffer, the preset in its metadata) or "
                     ".png (the tone-mapped image)");
}

void checkOutputs(const RenderOptions& o) {
  resolveOutputPath(o.out);
  if (!o.png.empty()) resolveOutputPath(o.png);
  formatOf(o.out, "-o");
  if (!o.png.empty() && formatOf(o.png, "--png") != ImageFormat::Png)
    failPath(o.png, "--png: the file must end in .png");
  if (!o.png.empty() && resolveOutputPath(o.png) == resolveOutputPath(o.out))
    failPath(o.png, "-o and --png name the same file");
  checkOutputWritable(o.out);
  if (!o.png.empty()) checkOutputWritable(o.png);
}

// Progress on stderr: a redrawn bar on a terminal, a plain line per 10% otherwise (logs, farms).
class Progress {
 public:
  explicit Progress(bool terminal) : terminal_(terminal) {}
  void update(double fraction, int64_t spp, double seconds, double samplesPerSecond) {
    fraction = std::min(1.0, fraction);
    if (terminal_) {
      const int width = 30, filled = static_cast<int>(fraction * width);
      std::fprintf(stderr, "\r[%s%s] %3.0f%%  %lld spp  %.1f s  %.2f Msamples/s ", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), 100.0 * fraction, static_cast<long long>(spp), seconds,
                   samplesPerSecond * 1e-6);
      std::fflush(stderr);
    } else if (static_cast<int>(fraction * 10) > lastDecile_) {
      lastDecile_ = static_cast<int>(fraction * 10);
      std::fprintf(stderr, "glow render: %3.0f%% %lld spp %.1f s %.2f Msamples/s\n", 100.0 * fraction,
                   static_cast<long long>(spp), seconds, samplesPerSecond * 1e-6);
    }
  }
  void finish() {
    if (terminal_) std::fprintf(stderr, "\n");
  }

 private:
  bool terminal_;
  int lastDecile_ = -1;
};

void run(const RenderOptions& o) {
  checkOutputs(o);
  std::optional<tbb::global_control> threads;
  if (o.threads) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(*o.threads));

  Scene scene = forScene(o.preset, [&] { return readPresetFile(o.preset); });
  if (!o.resolution.empty()) {
    const app::Size2 size = *app::parseSize(o.resolution, 1, 16384);  // checked by the parser
    scene.render.width = size.width;
    scene.render.height = size.height;
  }
  if (o.seed) scene.render.seed = *o.seed;
  if (!o.denoiser.empty())
    scene.render.denoiser = o.denoiser == "oidn" ? DenoiserKind::OpenImageDenoise : DenoiserKind::Builtin;
  if (o.denoise || scene.render.denoise) requireDenoiser(scene.render.denoiser);  // before hours of rendering
  // --time alone renders until the time is up (up to the preset's maximum sample count).
  const int64_t targetSpp = o.spp ? *o.spp : (o.seconds ? (int64_t{1} << 20) : scene.render.spp);
  scene.render.spp = targetSpp;
  // The film first: its size is the setting most likely to exceed the memory budget.
  forScene(o.preset, [&] { Film::requireMemoryFor(static_cast<int>(scene.render.width), static_cast<int>(scene.render.height)); });

  // The same stages the editor builds, then the one final-render path (pipeline/final_render.h).
  StageCache stages;
  std::shared_ptr<const SceneStages> built = forScene(o.preset, [&] { return stages.update(scene); });  // reads the meshes
  for (const std::string& m : built->strands->messages) std::cerr << "glow render: note: " << m << "\n";
  throwIfInterrupted();
  FinalRenderSettings settings;
  settings.samplesPerPixel = targetSpp;
  settings.seconds = o.seconds;
  settings.denoise = o.denoise || scene.render.denoise;
  settings.denoiser = scene.render.denoiser;

  Progress progress(isatty(STDERR_FILENO));
  CancelToken interrupted;  // a signal ends the render within a tile (core/interrupt.h)
  interrupted.interrupt = &interruptFlag();
  const std::optional<FinalImage> image =
      renderFinal(built->render, rendererOptions(scene.render), settings, interrupted, [&](const FinalRenderProgress& p) {
        progress.update(p.fraction, p.samplesPerPixel, p.seconds, p.samplesPerSecond);
      });
  progress.finish();
  throwIfInterrupted();
  if (!image) throw GlowError("the render was cancelled");
  if (image->partialPass) {
    const FilmBuffers& film = image->film;
    const uint64_t pixels = static_cast<uint64_t>(film.width) * static_cast<uint64_t>(film.height);
    const uint64_t ahead = image->samples - static_cast<uint64_t>(image->samplesPerPixel) * pixels;
    std::fprintf(stderr, "glow render: note: --time ran out during pass %lld: %.1f%% of the pixels have %lld samples, "
                 "the rest %lld (the samplecount channel says which)\n",
                 static_cast<long long>(image->samplesPerPixel + 1), 100.0 * static_cast<double>(ahead) / static_cast<double>(pixels),
                 static_cast<long long>(image->samplesPerPixel + 1), static_cast<long long>(image->samplesPerPixel));
  }
  const ToneCurve curve = o.linearPng ? ToneCurve::Linear : ToneCurve::AcesFitted;
  if (formatOf(o.out, "-o") == ImageFormat::Exr) writeFinalExr(o.out, *image, scene);
  else writeFinalPng(o.out, *image, scene, curve);
  if (!o.png.empty()) writeFinalPng(o.png, *image, scene, curve);
  if (image->rejectedSamples > 0)
    std::cerr << "glow render: note: " << image->rejectedSamples << " samples were NaN or infinite and counted as black\n";
  const double seconds = image->renderSeconds;
  std::printf("rendered %lldx%lld, %lld spp in %.2f s (%.3f Msamples/s), wrote %s%s%s\n",
              static_cast<long long>(scene.render.width), static_cast<long long>(scene.render.height),
              static_cast<long long>(image->samplesPerPixel), seconds, image->samples / std::max(seconds, 1e-9) * 1e-6,
              o.out.c_str(), o.png.empty() ? "" : " and ", o.png.c_str());
  if (!image->denoiseError.empty())
    throw GlowError(image->denoiseError + "; " + o.out + " was written without the denoised image");
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Path-trace a preset (MODEL.md section 4) to a multi-channel EXR: beauty, albedo, normal, depth, "
      "variance and sample count, with the preset in the metadata; optionally a tone-mapped PNG.");
  cmd->add_option("preset", o->preset, "Preset file (.json)")->required();
  cmd->add_option("--spp", o->spp, "Samples per pixel (default: the preset's render.spp)")
      ->transform(countIn(1, double(int64_t(1) << 20)));
  cmd->add_option("--time", o->seconds, "Stop after this many seconds (with --spp: whichever comes first)")
      ->check(numberIn(0.0, 1e9, true));
  cmd->add_option("--resolution", o->resolution, "Film size WxH (default: the preset's)")
      ->check(app::sizeValidator(1, 16384));
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")->transform(countIn(1, 1024));
  cmd->add_option("--seed", o->seed, "Sampler seed (default: the preset's render.seed)")->check(app::seedValidator());
  cmd->add_option("-o,--out", o->out,
                  "Output image: .exr (every buffer, the preset in its metadata) or .png (tone-mapped)")
      ->required();
  cmd->add_option("--png", o->png, "Also write a tone-mapped PNG (exposure + ACES fitted curve)");
  cmd->add_flag("--linear-png", o->linearPng, "Tone-map the PNG linearly (clip at 1) instead of ACES");
  cmd->add_flag("--denoise", o->denoise,
                "Denoise (also when the preset's render.denoise is set): denoised.R/G/B in the EXR, the PNG shows it");
  cmd->add_option("--denoiser", o->denoiser,
                  "builtin (the feature-guided a-trous filter) or oidn (Open Image Denoise, in builds with "
                  "GLOW_WITH_OIDN); default: the preset's render.denoiser")
      ->check(CLI::IsMember({"builtin", "oidn"}));
  cmd->callback([o] { run(*o); });
}

}  // namespace glow::cli
