// glow render PRESET: progressive path tracing of a preset to an EXR (+ PNG), headless
// (MODEL.md section 4, issue 4), of the whole frame or of a tile (--region, --tile) that
// `glow merge` puts together. Thin: parse, build the render scene, render, report, write.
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

void run(const RenderOptions& o) {
  checkOutputs(o);
  std::optional<tbb::global_control> threads;
  if (o.threads) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(*o.threads));

  Scene scene = applyPresetEdits(forScene(o.preset, [&] { return readPresetFile(o.preset); }), o.edits.edits());
  const int64_t targetSpp = o.quality.apply(scene);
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
  if (o.denoise && region)
    std::cerr << "glow render: note: a tile is not denoised; glow merge denoises the whole frame\n";
  if (denoise) requireDenoiser(scene.render.denoiser);  // before hours of rendering
  // The film first: its size is the setting most likely to exceed the memory budget.
  forScene(o.preset, [&] {
    Film::requireMemoryFor(region ? region->width() : width, region ? region->height() : height);
  });

  // The same stages the editor builds, then the one final-render path (pipeline/final_render.h).
  StageCache stages;
  std::shared_ptr<const SceneStages> built = forScene(o.preset, [&] { return stages.update(scene); });  // reads the meshes
  for (const std::string& m : built->strands->messages) std::cerr << "glow render: note: " << m << "\n";
  throwIfInterrupted();

  ProgressBar progress("glow render", isatty(STDERR_FILENO));
  FinalRenderRequest request;
  request.spp = targetSpp;
  request.seconds = o.quality.seconds;
  request.region = region;
  request.denoise = denoise;
  request.denoiser = scene.render.denoiser;
  request.cancel.interrupt = &interruptFlag();  // a signal ends the render within a tile (core/interrupt.h)
  request.progress = [&](const FinalRenderProgress& p) { progress.update(p); };
  const FinalRender render = renderFinal(Renderer(built->render, rendererOptions(scene.render)), request);
  progress.finish();
  throwIfInterrupted();
  if (render.cancelled) throw GlowError("the render was cancelled");
  if (render.partialPass) {
    const FilmBuffers& film = render.film;
    const uint64_t pixels = static_cast<uint64_t>(film.width) * static_cast<uint64_t>(film.height);
    const uint64_t ahead = render.samples - static_cast<uint64_t>(render.spp) * pixels;
    std::fprintf(stderr, "glow render: note: --time ran out during pass %lld: %.1f%% of the pixels have %lld samples, "
                 "the rest %lld (the samplecount channel says which)\n",
                 static_cast<long long>(render.spp + 1), 100.0 * static_cast<double>(ahead) / static_cast<double>(pixels),
                 static_cast<long long>(render.spp + 1), static_cast<long long>(render.spp));
  }
  const ToneCurve curve = o.linearPng ? ToneCurve::Linear : ToneCurve::AcesFitted;
  if (formatOf(o.out, "-o") == ImageFormat::Exr) writeFinalExr(o.out, render, scene);
  else writeFinalPng(o.out, render, scene, curve);
  if (!o.png.empty()) writeFinalPng(o.png, render, scene, curve);
  if (render.rejected > 0)
    std::cerr << "glow render: note: " << render.rejected << " samples were NaN or infinite and counted as black\n";
  const PixelBounds& b = render.region;
  const std::string where = region ? " pixels " + std::to_string(b.x0) + "," + std::to_string(b.y0) + "," +
                                         std::to_string(b.x1) + "," + std::to_string(b.y1) + " of" : "";
  std::printf("rendered%s %dx%d, %lld spp in %.2f s (%.3f Msamples/s), wrote %s%s%s\n", where.c_str(), width, height,
              static_cast<long long>(render.spp), render.seconds,
              render.samples / std::max(render.seconds, 1e-9) * 1e-6, o.out.c_str(), o.png.empty() ? "" : " and ",
              o.png.c_str());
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
  addPresetEditOption(*cmd, o->edits);
  cmd->callback([o] { run(*o); });
}

}  // namespace glow::cli
