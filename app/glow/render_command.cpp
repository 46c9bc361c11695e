// glow render PRESET: progressive path tracing of a preset to an EXR (+ PNG), headless
// (MODEL.md section 4, issue 4), of the whole frame or of a tile (--region, --tile) that
// `glow merge` puts together. Thin: parse, build the render scene, render, report, write.
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "commands.h"
#include "common/cli_values.h"
#include "common_options.h"
#include "number_options.h"
#include "progress_bar.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "io/preset.h"
#include "pipeline/final_render.h"
#include "pipeline/shard.h"
#include "pipeline/stage_cache.h"
#include "render/colour_config.h"
#include "render/oidn_denoiser.h"

namespace glow::cli {

namespace {

struct RenderOptions {
  std::string preset, out, png;
  RenderQualityOptions quality;
  PresetEditOptions edits;
  std::optional<int> threads;
  std::optional<uint64_t> seed;
  std::string region, tile;  // X0,Y0,X1,Y1 / I/N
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

void run(const RenderOptions& o, Report& report) {
  checkOutputs(o);
  std::optional<tbb::global_control> threads;
  if (o.threads) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(*o.threads));

  using Clock = std::chrono::steady_clock;
  const auto loadStart = Clock::now();
  Scene scene = applyPresetEdits(forScene(o.preset, [&] { return readPresetFile(o.preset); }), o.edits.edits());
  const int64_t targetSpp = o.quality.apply(scene);
  if (o.half) scene.render.half_float = true;  // the EXR's colour passes, and the preset it stores says so
  if (o.seed) scene.render.seed = *o.seed;
  if (!o.denoiser.empty())
    scene.render.denoiser = o.denoiser == "oidn" ? DenoiserKind::OpenImageDenoise : DenoiserKind::Builtin;
  const int width = static_cast<int>(scene.render.width), height = static_cast<int>(scene.render.height);
  std::optional<PixelBounds> region;
  if (!o.region.empty()) region = parsePixelBounds(o.region, width, height, "--region");
  if (!o.tile.empty()) region = tileBounds(width, height, parseShard(o.tile, "--tile"));
  // A tile is not denoised: the filter reaches across tile borders, so `glow merge` denoises the
  // whole frame instead.
  const bool denoise = (o.denoise || scene.render.denoise) && !region;
  if (o.denoise && region) report.note("a tile is not denoised; glow merge denoises the whole frame");
  if (scene.render.adaptive && region)
    report.note("a tile samples uniformly, spp in every pixel (render.adaptive compares a pixel with the whole frame)");
  if (denoise) requireDenoiser(scene.render.denoiser);  // before hours of rendering
  // The OCIO display and view of a PNG, before the render (a typo costs nothing).
  if (!o.png.empty() || lowerExtension(o.out) == ".png")
    ColourConfig::active()->displayTransform(o.display, o.linearPng ? "Standard" : o.view);
  // The film first: its size is the setting most likely to exceed the memory budget.
  forScene(o.preset, [&] {
    Film::requireMemoryFor(region ? region->width() : width, region ? region->height() : height);
  });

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

  ProgressBar progress("glow render", isatty(STDERR_FILENO));
  FinalRenderRequest request;
  request.spp = targetSpp;
  request.seconds = o.quality.seconds;
  request.region = region;
  request.denoise = denoise;
  request.denoiser = scene.render.denoiser;
  request.cancel.interrupt = &interruptFlag();  // a signal ends the render within a tile (core/interrupt.h)
  request.progress = [&](const FinalRenderProgress& p) {
    if (report.showProgress()) progress.update(p);
  };
  // A PNG without the denoiser reads no feature buffer: no level-set trace (IntegratorSettings).
  const std::string outFormat = outputFormat(o.out, {".exr", ".png"}, "-o");
  RendererOptions options = rendererOptions(scene.render);
  options.integrator.glowSurfaceFeatures = outFormat == ".exr" || denoise;
  const FinalRender render = renderFinal(Renderer(built->render, options), request);
  if (report.showProgress()) progress.finish();
  throwIfInterrupted();
  if (render.cancelled) throw GlowError("the render was cancelled");
  if (render.partialPass) {
    const FilmBuffers& film = render.film;
    const uint64_t pixels = static_cast<uint64_t>(film.width) * static_cast<uint64_t>(film.height);
    char note[256];
    std::snprintf(note, sizeof note,
                  "--time ran out during the last pass: %.1f%% of the pixels got its samples, the rest stopped at the "
                  "one before (the Sample Count pass says how many each has)",
                  100.0 * static_cast<double>(render.partialPixels) / static_cast<double>(pixels));
    report.note(note);
  }
  const auto writeStart = Clock::now();
  const std::string view = o.linearPng ? std::string("Standard") : o.view;
  if (outFormat == ".exr") writeFinalExr(o.out, render, scene);
  else writeFinalPng(o.out, render, scene, o.display, view);
  report.wrote(o.out, outFormat.substr(1));
  if (!o.png.empty()) {
    writeFinalPng(o.png, render, scene, o.display, view);
    report.wrote(o.png, "png");
  }
  report.detail("write: " + std::to_string(std::chrono::duration<double>(Clock::now() - writeStart).count()) + " s");
  if (render.rejected > 0)
    report.note(std::to_string(render.rejected) + " samples were NaN or infinite and counted as black");
  const PixelBounds& b = render.region;
  const std::string where = region ? " pixels " + std::to_string(b.x0) + "," + std::to_string(b.y0) + "," +
                                         std::to_string(b.x1) + "," + std::to_string(b.y1) + " of" : "";
  char line[4096];
  std::snprintf(line, sizeof line, "rendered%s %dx%d, %lld spp in %.2f s (%.3f Msamples/s), wrote %s%s%s", where.c_str(),
                width, height, static_cast<long long>(render.spp), render.seconds,
                render.samples / std::max(render.seconds, 1e-9) * 1e-6, o.out.c_str(), o.png.empty() ? "" : " and ",
                o.png.c_str());
  report.summaryLine(line);
  Json& summary = report.summary();
  summary["width"] = width;
  summary["height"] = height;
  if (region) summary["region"] = {b.x0, b.y0, b.x1, b.y1};
  summary["samples_per_pixel"] = render.spp;
  summary["partial_pass"] = render.partialPass;
  summary["samples"] = render.samples;
  summary["render_seconds"] = render.seconds;
  summary["samples_per_second"] = render.samples / std::max(render.seconds, 1e-9);
  summary["rejected_samples"] = render.rejected;
  summary["seed"] = scene.render.seed;
  summary["denoised"] = !render.denoised.empty();
  summary["denoise_seconds"] = render.denoiseSeconds;
  summary["half_float"] = scene.render.half_float;
  summary["strands"] = built->glow->strandCount();
  summary["solver"] = solverFlagsJson(solver);
  // The stages' wall times, as --verbose prints them (the scaling plots of docs/performance.md).
  summary["stage_seconds"] = {{"meshes", 1e-3 * t.meshesMs},       {"surfaces", 1e-3 * t.surfacesMs},
                              {"materials", 1e-3 * t.materialsMs}, {"environment", 1e-3 * t.environmentMs},
                              {"strands", 1e-3 * t.strandsMs},     {"discharge", 1e-3 * t.glowMs},
                              {"glow_light", 1e-3 * t.glowLightMs}, {"all", 1e-3 * t.renderMs}};
  if (!render.denoiseError.empty())
    throw GlowError(render.denoiseError + "; " + o.out + " was written without the denoised image");
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Path-trace a preset (MODEL.md section 4) to a multi-channel EXR: beauty, albedo, normal, depth, "
      "variance and sample count, with the preset in the metadata; optionally a tone-mapped PNG. --region or "
      "--tile renders a part of the frame for glow merge.");
  cmd->add_option("preset", o->preset, "Preset file (.json)")->required();
  addRenderQualityOptions(*cmd, o->quality);
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")->transform(countIn(1, 1024));
  cmd->add_option("--seed", o->seed, "Sampler seed (default: the preset's render.seed)")->check(app::seedValidator());
  auto* region = cmd->add_option("--region", o->region,
                                 "Render only pixels [X0, X1) x [Y0, Y1): X0,Y0,X1,Y1 (a tile for glow merge)");
  cmd->add_option("--tile", o->tile, "Render tile I of N (0-based): a band of whole rows, for glow merge")
      ->excludes(region);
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
  addPresetEditOption(*cmd, o->edits);
  auto common = addCommonOptions(*cmd);
  cmd->callback([o, common] { runReported("render", *common, [&](Report& r) { run(*o, r); }); });
}

}  // namespace glow::cli
