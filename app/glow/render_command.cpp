// glow render PRESET: progressive path tracing of a preset to an EXR (+ PNG), headless
// (MODEL.md section 4, issue 4). Thin: parse, build the render scene, run passes, report, write.
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "commands.h"
#include "common/cli_values.h"
#include "common_options.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "io/preset.h"
#include "number_options.h"
#include "pipeline/final_render.h"
#include "pipeline/stage_cache.h"
#include "render/colour_config.h"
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
  bool half = false;
  std::string display, view;  // OCIO display and view of the PNG; empty: the config's defaults
  std::string denoiser;  // "builtin" or "oidn"; empty: the preset's render.denoiser
};

// The output rules (io/atomic_file.h): -o is an EXR or a PNG by its extension, --png a PNG and
// not the same file; both checked before any rendering, so a bad name or an unwritable folder is
// said at once, not after hours.
void checkOutputs(const RenderOptions& o) {
  resolveOutputPath(o.out);
  if (!o.png.empty()) resolveOutputPath(o.png);
  outputFormat(o.out, {".exr", ".png"}, "-o");
  if (!o.png.empty() && outputFormat(o.png, {".exr", ".png"}, "--png") != ".png")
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

void run(const RenderOptions& o, Report& report) {
  checkOutputs(o);
  std::optional<tbb::global_control> threads;
  if (o.threads) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(*o.threads));

  using Clock = std::chrono::steady_clock;
  const auto loadStart = Clock::now();
  Scene scene = forScene(o.preset, [&] { return readPresetFile(o.preset); });
  if (!o.resolution.empty()) {
    const app::Size2 size = *app::parseSize(o.resolution, 1, 16384);  // checked by the parser
    scene.render.width = size.width;
    scene.render.height = size.height;
  }
  if (o.half) scene.render.half_float = true;  // the EXR's colour passes, and the preset it stores says so
  if (o.seed) scene.render.seed = *o.seed;
  if (!o.denoiser.empty())
    scene.render.denoiser = o.denoiser == "oidn" ? DenoiserKind::OpenImageDenoise : DenoiserKind::Builtin;
  if (o.denoise || scene.render.denoise) requireDenoiser(scene.render.denoiser);  // before hours of rendering
  // The OCIO display and view of a PNG, before the render (a typo costs nothing).
  if (!o.png.empty() || lowerExtension(o.out) == ".png")
    ColourConfig::active()->displayTransform(o.display, o.linearPng ? "Standard" : o.view);
  // --time alone renders until the time is up (up to the preset's maximum sample count).
  const int64_t targetSpp = o.spp ? *o.spp : (o.seconds ? (int64_t{1} << 20) : scene.render.spp);
  scene.render.spp = targetSpp;
  // The film first: its size is the setting most likely to exceed the memory budget.
  forScene(o.preset, [&] { Film::requireMemoryFor(static_cast<int>(scene.render.width), static_cast<int>(scene.render.height)); });

  // The same stages the editor builds, then the one final-render path (pipeline/final_render.h).
  StageCache stages;
  std::shared_ptr<const SceneStages> built = forScene(o.preset, [&] { return stages.update(scene); });  // reads the meshes
  const StageTimings& t = stages.timings();
  report.detail("load and stages: " + std::to_string(std::chrono::duration<double>(Clock::now() - loadStart).count()) + " s");
  report.detail("strands and discharge: " + std::to_string(1e-3 * (t.strandsMs + t.glowMs)) + " s");
  report.detail("render scene (BVH, materials, environment, glow light): " +
                std::to_string(1e-3 * (t.surfacesMs + t.materialsMs + t.environmentMs + t.glowLightMs)) + " s");
  for (const std::string& m : built->strands->messages) report.note(m);
  const StrandDiagnostics solver = built->glow->diagnostics();
  report.detail(std::to_string(built->glow->strandCount()) + " strands, solver flags: " + describeFlags(solver));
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
        if (report.showProgress()) progress.update(p.fraction, p.samplesPerPixel, p.seconds, p.samplesPerSecond);
      });
  if (report.showProgress()) progress.finish();
  throwIfInterrupted();
  if (!image) throw GlowError("the render was cancelled");
  if (image->partialPass) {
    const FilmBuffers& film = image->film;
    const uint64_t pixels = static_cast<uint64_t>(film.width) * static_cast<uint64_t>(film.height);
    const uint64_t ahead = image->samples - static_cast<uint64_t>(image->samplesPerPixel) * pixels;
    char note[256];
    std::snprintf(note, sizeof note,
                  "--time ran out during pass %lld: %.1f%% of the pixels have %lld samples, the rest %lld (the "
                  "Sample Count pass says which)",
                  static_cast<long long>(image->samplesPerPixel + 1), 100.0 * static_cast<double>(ahead) / static_cast<double>(pixels),
                  static_cast<long long>(image->samplesPerPixel + 1), static_cast<long long>(image->samplesPerPixel));
    report.note(note);
  }
  const auto writeStart = Clock::now();
  const std::string view = o.linearPng ? std::string("Standard") : o.view;
  const std::string outFormat = outputFormat(o.out, {".exr", ".png"}, "-o");
  if (outFormat == ".exr") writeFinalExr(o.out, *image, scene);
  else writeFinalPng(o.out, *image, scene, o.display, view);
  report.wrote(o.out, outFormat.substr(1));
  if (!o.png.empty()) {
    writeFinalPng(o.png, *image, scene, o.display, view);
    report.wrote(o.png, "png");
  }
  report.detail("write: " + std::to_string(std::chrono::duration<double>(Clock::now() - writeStart).count()) + " s");
  if (image->rejectedSamples > 0)
    report.note(std::to_string(image->rejectedSamples) + " samples were NaN or infinite and counted as black");
  const double seconds = image->renderSeconds;
  char line[4096];
  std::snprintf(line, sizeof line, "rendered %lldx%lld, %lld spp in %.2f s (%.3f Msamples/s), wrote %s%s%s",
                static_cast<long long>(scene.render.width), static_cast<long long>(scene.render.height),
                static_cast<long long>(image->samplesPerPixel), seconds, image->samples / std::max(seconds, 1e-9) * 1e-6,
                o.out.c_str(), o.png.empty() ? "" : " and ", o.png.c_str());
  report.summaryLine(line);
  Json& summary = report.summary();
  summary["width"] = scene.render.width;
  summary["height"] = scene.render.height;
  summary["samples_per_pixel"] = image->samplesPerPixel;
  summary["partial_pass"] = image->partialPass;
  summary["samples"] = image->samples;
  summary["render_seconds"] = seconds;
  summary["samples_per_second"] = image->samples / std::max(seconds, 1e-9);
  summary["rejected_samples"] = image->rejectedSamples;
  summary["seed"] = scene.render.seed;
  summary["denoised"] = !image->denoised.empty();
  summary["half_float"] = scene.render.half_float;
  summary["strands"] = built->glow->strandCount();
  summary["solver"] = solverFlagsJson(solver);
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
                  "Output image: .exr (every buffer in Cycles' layers, the preset in its metadata) or .png (through the "
                  "OpenColorIO display/view, as --png)")
      ->required();
  cmd->add_option("--png", o->png,
                  "Also write a PNG for people: exposure, then the OpenColorIO display/view (default: the config's, "
                  "built-in: sRGB / ACES 1.0 - SDR Video)");
  cmd->add_option("--display", o->display, "OCIO display of the PNG (default: the config's default display)");
  cmd->add_option("--view", o->view, "OCIO view of the PNG (default: the display's default view)");
  cmd->add_flag("--linear-png", o->linearPng, "The PNG without a tone curve: the view \"Standard\" (sRGB curve, clipped)")
      ->excludes("--view");
  cmd->add_flag("--denoise", o->denoise,
                "Denoise (also when the preset's render.denoise is set): the EXR's Combined is the denoised image (Noisy Image the raw one), the PNG shows it");
  cmd->add_option("--denoiser", o->denoiser,
                  "builtin (the feature-guided a-trous filter) or oidn (Open Image Denoise, in builds with "
                  "GLOW_WITH_OIDN); default: the preset's render.denoiser")
      ->check(CLI::IsMember({"builtin", "oidn"}));
  cmd->add_flag("--half", o->half,
                "Write the EXR's colour passes as 16-bit half floats (depth, normals, variances and sample counts stay "
                "32-bit; also when the preset's render.half_float is set)");
  auto common = addCommonOptions(*cmd);
  cmd->callback([o, common] { runReported("render", *common, [&](Report& r) { run(*o, r); }); });
}

}  // namespace glow::cli
