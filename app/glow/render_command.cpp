// glow render PRESET: progressive path tracing of a preset to an EXR (+ PNG), headless
// (MODEL.md section 4, issue 4). Thin: parse, build the render scene, run passes, report, write.
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.h"
#include "common_options.h"
#include "core/error.h"
#include "io/output_path.h"
#include "io/preset.h"
#include "render/colour_config.h"
#include "render/denoiser.h"
#include "render/oidn_denoiser.h"
#include "render/glow_scene.h"
#include "render/image_output.h"
#include "render/renderer.h"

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

using Clock = std::chrono::steady_clock;

void applyResolution(const std::string& text, RenderSettings& r) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w < 1 || h < 1 || w > 16384 || h > 16384)
    throw GlowError("--resolution: expected WxH with W and H in [1, 16384], got \"" + text + "\"");
  r.width = w;
  r.height = h;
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
  // The outputs first (io/output_path.h): a bad name or an unwritable folder costs no render.
  requireOutputPath(o.out, {".exr"});
  if (!o.png.empty()) requireOutputPath(o.png, {".png"});
  std::optional<tbb::global_control> threads;
  if (o.threads) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(*o.threads));

  auto stageStart = Clock::now();
  auto stageDone = [&](const char* what) {
    report.detail(std::string(what) + ": " + std::to_string(std::chrono::duration<double>(Clock::now() - stageStart).count()) + " s");
    stageStart = Clock::now();
  };
  LoadedScene loaded = loadScene(o.preset);
  stageDone("load");
  Scene& scene = loaded.scene;
  if (!o.resolution.empty()) applyResolution(o.resolution, scene.render);
  if (o.seed) scene.render.seed = *o.seed;
  if (!o.denoiser.empty())
    scene.render.denoiser = o.denoiser == "oidn" ? DenoiserKind::OpenImageDenoise : DenoiserKind::Builtin;
  if (o.denoise || scene.render.denoise) requireDenoiser(scene.render.denoiser);  // before hours of rendering
  if (!o.png.empty()) ColourConfig::active()->displayTransform(o.display, o.linearPng ? "Standard" : o.view);
  // --time alone renders until the time is up (up to the preset's maximum sample count).
  const int64_t targetSpp = o.spp ? *o.spp : (o.seconds ? (int64_t{1} << 20) : scene.render.spp);
  scene.render.spp = targetSpp;

  std::vector<std::string> messages;
  auto glow = std::make_shared<const GlowField>(makeGlowField(scene, loaded.geometry, &messages));
  for (const std::string& m : messages) report.note(m);
  stageDone("strands and discharge");
  const StrandDiagnostics solver = glow->diagnostics();
  report.detail(std::to_string(glow->strandCount()) + " strands, solver flags: " + describeFlags(solver));
  const Renderer renderer(buildRenderScene(scene, loaded.geometry, glow), rendererOptions(scene.render));
  stageDone("render scene (BVH, lights)");
  Film film(static_cast<int>(scene.render.width), static_cast<int>(scene.render.height));

  Progress progress(isatty(STDERR_FILENO));
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  int64_t done = 0;
  uint64_t samples = 0;
  while (done < targetSpp && !(o.seconds && elapsed() >= *o.seconds)) {
    samples += renderer.renderPass(film, 1).samples;
    ++done;
    const double t = elapsed();
    // Whichever limit is nearer decides how far along the render is.
    const double bySamples = static_cast<double>(done) / targetSpp, byTime = o.seconds ? t / *o.seconds : 0.0;
    if (report.showProgress()) progress.update(std::max(bySamples, byTime), done, t, samples / t);
  }
  if (report.showProgress()) progress.finish();
  const double seconds = elapsed();
  stageStart = Clock::now();

  const FilmBuffers buffers = film.resolve();
  DenoisedImage denoised;
  std::string denoiseError;  // a denoiser failing at run time must not lose the render
  if (o.denoise || scene.render.denoise) {
    try {
      denoised = glow::denoise(denoiserInput(buffers), scene.render.denoiser);
    } catch (const GlowError& e) {
      denoiseError = e.what();
    }
  }
  const double exposure = exposureScale(scene.camera);
  ExrOptions exr;
  exr.exposureScale = exposure;
  exr.presetJson = presetToText(scene);
  exr.attributes = {{"glow:spp", std::to_string(done)},
                    {"glow:render_seconds", std::to_string(seconds)},
                    {"glow:rejected_samples", std::to_string(film.rejectedSamples())}};
  exr.denoised = denoised.rgb;
  exr.halfColour = o.half || scene.render.half_float;
  writeExr(o.out, buffers, exr);
  report.wrote(o.out, "exr");
  if (!o.png.empty()) {
    writePng(o.png, buffers, {exposure, o.display, o.linearPng ? std::string("Standard") : o.view, denoised.rgb});
    report.wrote(o.png, "png");
  }
  stageDone("denoise and write");
  if (film.rejectedSamples() > 0)
    report.note(std::to_string(film.rejectedSamples()) + " samples were NaN or infinite and counted as black");
  char line[4096];
  std::snprintf(line, sizeof line, "rendered %lldx%lld, %lld spp in %.2f s (%.3f Msamples/s), wrote %s%s%s",
                static_cast<long long>(scene.render.width), static_cast<long long>(scene.render.height),
                static_cast<long long>(done), seconds, samples / std::max(seconds, 1e-9) * 1e-6, o.out.c_str(),
                o.png.empty() ? "" : " and ", o.png.c_str());
  report.summaryLine(line);
  Json& summary = report.summary();
  summary["width"] = scene.render.width;
  summary["height"] = scene.render.height;
  summary["samples_per_pixel"] = done;
  summary["samples"] = samples;
  summary["render_seconds"] = seconds;
  summary["samples_per_second"] = samples / std::max(seconds, 1e-9);
  summary["rejected_samples"] = film.rejectedSamples();
  summary["seed"] = scene.render.seed;
  summary["denoised"] = !denoised.rgb.empty();
  summary["half_float"] = exr.halfColour;
  summary["strands"] = glow->strandCount();
  summary["solver"] = solverFlagsJson(solver);
  if (!denoiseError.empty())
    throw GlowError(denoiseError + "; " + o.out + " was written without the denoised image");
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Path-trace a preset (MODEL.md section 4) to a multi-channel EXR: beauty, albedo, normal, depth, "
      "variance and sample count, with the preset in the metadata; optionally a tone-mapped PNG.");
  cmd->add_option("preset", o->preset, "Preset file (.json)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--spp", o->spp, "Samples per pixel (default: the preset's render.spp)")
      ->check(CLI::Range(int64_t(1), int64_t(1) << 20));
  cmd->add_option("--time", o->seconds, "Stop after this many seconds (with --spp: whichever comes first)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--resolution", o->resolution, "Film size WxH (default: the preset's)");
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--seed", o->seed, "Sampler seed (default: the preset's render.seed)");
  cmd->add_option("-o,--out", o->out, "Output EXR (.exr: a new name or a regular file)")->required();
  cmd->add_option("--png", o->png,
                  "Also write a PNG for people: exposure, then the OpenColorIO display/view (default: the config's, "
                  "built-in: sRGB / ACES 1.0 - SDR Video)");
  cmd->add_option("--display", o->display, "OCIO display of the PNG (default: the config's default display)");
  cmd->add_option("--view", o->view, "OCIO view of the PNG (default: the display's default view)");
  cmd->add_flag("--linear-png", o->linearPng, "The PNG without a tone curve: the view \"Standard\" (sRGB curve, clipped)")
      ->excludes("--view");
  cmd->add_flag("--denoise", o->denoise,
                "Denoise (also when the preset's render.denoise is set): denoised.R/G/B in the EXR, the PNG shows it");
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
