// glow render PRESET: progressive path tracing of a preset to an EXR (+ PNG), headless
// (MODEL.md section 4, issue 4), of the whole frame or of a tile (--region, --tile) that
// `glow merge` puts together. Thin: parse, build the render scene, render, report, write.
#include <tbb/global_control.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "common_options.h"
#include "progress_bar.h"
#include "core/error.h"
#include "io/preset.h"
#include "pipeline/final_render.h"
#include "pipeline/shard.h"
#include "render/denoiser.h"
#include "render/glow_scene.h"
#include "render/oidn_denoiser.h"
#include "render/render_scene.h"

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

void run(const RenderOptions& o) {
  std::optional<tbb::global_control> threads;
  if (o.threads) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<size_t>(*o.threads));

  LoadedScene loaded = loadScene(o.preset, o.edits.edits());
  Scene& scene = loaded.scene;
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

  std::vector<std::string> messages;
  auto glow = std::make_shared<const GlowField>(makeGlowField(scene, loaded.geometry, &messages));
  for (const std::string& m : messages) std::cerr << "glow render: note: " << m << "\n";
  const Renderer renderer(buildRenderScene(scene, loaded.geometry, glow), rendererOptions(scene.render));

  ProgressBar progress("glow render", isatty(STDERR_FILENO));
  FinalRenderRequest request;
  request.spp = targetSpp;
  request.seconds = o.quality.seconds;
  request.region = region;
  request.progress = [&](const FinalRenderProgress& p) { progress.update(p); };
  const FinalRender render = renderFinal(renderer, request);
  progress.finish();

  DenoisedImage denoised;
  std::string denoiseError;  // a denoiser failing at run time must not lose the render
  if (denoise) {
    try {
      denoised = glow::denoise(denoiserInput(render.film), scene.render.denoiser);
    } catch (const GlowError& e) {
      denoiseError = e.what();
    }
  }
  ExrOptions exr = finalRenderExrOptions(scene, render, true);
  exr.denoised = denoised.rgb;
  writeExr(o.out, render.film, exr);
  if (!o.png.empty())
    writePng(o.png, render.film,
             {exposureScale(scene.camera), o.linearPng ? ToneCurve::Linear : ToneCurve::AcesFitted, denoised.rgb});
  if (render.rejected > 0)
    std::cerr << "glow render: note: " << render.rejected << " samples were NaN or infinite and counted as black\n";
  const PixelBounds& b = render.region;
  const std::string where = region ? " pixels " + std::to_string(b.x0) + "," + std::to_string(b.y0) + "," +
                                         std::to_string(b.x1) + "," + std::to_string(b.y1) + " of" : "";
  std::printf("rendered%s %dx%d, %lld spp in %.2f s (%.3f Msamples/s), wrote %s%s%s\n", where.c_str(), width, height,
              static_cast<long long>(render.spp), render.seconds,
              render.samples / std::max(render.seconds, 1e-9) * 1e-6, o.out.c_str(), o.png.empty() ? "" : " and ",
              o.png.c_str());
  if (!denoiseError.empty())
    throw GlowError(denoiseError + "; " + o.out + " was written without the denoised image");
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Path-trace a preset (MODEL.md section 4) to a multi-channel EXR: beauty, albedo, normal, depth, "
      "variance and sample count, with the preset in the metadata; optionally a tone-mapped PNG. --region or "
      "--tile renders a part of the frame for glow merge.");
  cmd->add_option("preset", o->preset, "Preset file (.json)")->required()->check(CLI::ExistingFile);
  addRenderQualityOptions(*cmd, o->quality);
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--seed", o->seed, "Sampler seed (default: the preset's render.seed)");
  auto* region = cmd->add_option("--region", o->region,
                                 "Render only pixels [X0, X1) x [Y0, Y1): X0,Y0,X1,Y1 (a tile for glow merge)");
  cmd->add_option("--tile", o->tile, "Render tile I of N (0-based): a band of whole rows, for glow merge")
      ->excludes(region);
  cmd->add_option("-o,--out", o->out, "Output EXR")->required();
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
