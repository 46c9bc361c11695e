// glow merge TILES... -o full.exr: the tiles of `glow render --region/--tile` put back into one
// frame. Every tile must come from the same preset and sample count, and together they must
// cover the frame exactly once; the merged file equals the whole-frame render bit for bit on
// every channel (a pixel's samples depend on its place in the frame alone). The exposure is
// applied here, once, and the whole frame is denoised here when asked.
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "core/error.h"
#include "common_options.h"
#include "io/atomic_file.h"
#include "io/preset.h"
#include "pipeline/final_render.h"
#include "render/camera.h"
#include "render/denoiser.h"
#include "render/oidn_denoiser.h"

namespace glow::cli {

namespace {

struct MergeOptions {
  std::vector<std::string> tiles;
  std::string out, png;
  bool denoise = false;
};

// Copies the rows of a tile's buffer into the frame's.
template <class T>
void place(FilmPlane<T>& frame, const FilmPlane<T>& tile, const ExrWindow& w, int tileWidth, int tileHeight) {
  const size_t stride = tile.size() / (static_cast<size_t>(tileWidth) * tileHeight);
  for (int y = 0; y < tileHeight; ++y)
    std::copy_n(tile.begin() + static_cast<size_t>(y) * tileWidth * stride, tileWidth * stride,
                frame.begin() + (static_cast<size_t>(w.y + y) * w.fullWidth + w.x) * stride);
}

void run(const MergeOptions& o, Report& report) {
  // The output rules (io/atomic_file.h), before any tile is read.
  checkOutputWritable(o.out, {".exr"}, "-o");
  if (!o.png.empty()) checkOutputWritable(o.png, {".png"}, "--png");
  std::vector<ExrFilm> tiles;
  for (const std::string& path : o.tiles) {
    ExrFilm t = readExr(path);
    if (t.attribute(kTileAttribute) != "1")
      throw GlowError(path + " is not a tile (render tiles with glow render --region X0,Y0,X1,Y1 or --tile I/N)");
    if (!tiles.empty()) {
      const ExrFilm& first = tiles.front();
      if (t.presetJson != first.presetJson)
        throw GlowError(path + " was rendered from a different preset than " + o.tiles.front() +
                        " (their glow:preset metadata differ)");
      if (t.attribute("glow:spp") != first.attribute("glow:spp"))
        throw GlowError(path + " has " + t.attribute("glow:spp") + " spp but " + o.tiles.front() + " has " +
                        first.attribute("glow:spp") + "; tiles that merge into one frame are rendered with one --spp");
    }
    tiles.push_back(std::move(t));
  }
  const int width = tiles.front().window.fullWidth, height = tiles.front().window.fullHeight;
  const size_t n = static_cast<size_t>(width) * height;
  // Every pixel exactly once.
  std::vector<int> owner(n, -1);
  for (size_t t = 0; t < tiles.size(); ++t) {
    const ExrWindow& w = tiles[t].window;
    for (int y = w.y; y < w.y + tiles[t].film.height; ++y)
      for (int x = w.x; x < w.x + tiles[t].film.width; ++x) {
        int& o_ = owner[static_cast<size_t>(y) * width + x];
        if (o_ >= 0)
          throw GlowError(o.tiles[t] + " and " + o.tiles[o_] + " overlap: both hold pixel (" + std::to_string(x) +
                          ", " + std::to_string(y) + ")");
        o_ = static_cast<int>(t);
      }
  }
  const auto gap = std::find(owner.begin(), owner.end(), -1);
  if (gap != owner.end()) {
    const size_t i = static_cast<size_t>(gap - owner.begin());
    throw GlowError("the tiles do not cover the " + std::to_string(width) + "x" + std::to_string(height) +
                    " frame: " + std::to_string(std::count(owner.begin(), owner.end(), -1)) +
                    " pixels are missing, the first at (" + std::to_string(i % width) + ", " +
                    std::to_string(i / width) + ")");
  }

  FilmBuffers frame;
  frame.width = width;
  frame.height = height;
  auto size = [&](FilmPlane<float> FilmBuffers::*b) {
    (frame.*b).resize(n * ((tiles.front().film.*b).size() / (tiles.front().film.width * tiles.front().film.height)));
  };
  for (auto b : {&FilmBuffers::beauty, &FilmBuffers::albedo, &FilmBuffers::normal, &FilmBuffers::depth,
                 &FilmBuffers::variance, &FilmBuffers::emission, &FilmBuffers::emissionVariance,
                 &FilmBuffers::scatteredVariance, &FilmBuffers::surfaceAlbedo, &FilmBuffers::surfaceNormal,
                 &FilmBuffers::surfaceDepth}) {
    size(b);
    for (const ExrFilm& t : tiles) place(frame.*b, t.film.*b, t.window, t.film.width, t.film.height);
  }
  frame.sampleCount.resize(n);
  for (const ExrFilm& t : tiles) place(frame.sampleCount, t.film.sampleCount, t.window, t.film.width, t.film.height);

  const Scene scene = parsePreset(tiles.front().presetJson, o.tiles.front() + " (glow:preset)",
                                  std::filesystem::path(o.tiles.front()).parent_path().string());
  const bool denoise = o.denoise || scene.render.denoise;
  if (denoise) requireDenoiser(scene.render.denoiser);

  uint64_t rejected = 0;
  double seconds = 0.0;
  for (const ExrFilm& t : tiles) {
    rejected += std::stoull("0" + t.attribute("glow:rejected_samples"));
    seconds += std::stod("0" + t.attribute("glow:render_seconds"));
  }
  FinalRender whole;
  whole.film = std::move(frame);
  whole.region = {0, 0, width, height};
  whole.frameWidth = width;
  whole.frameHeight = height;
  whole.spp = std::stoll(tiles.front().attribute("glow:spp"));
  whole.rejected = rejected;
  whole.seconds = seconds;
  // The same denoiser step and EXR description as a whole-frame `glow render`.
  if (denoise) denoiseFinal(whole, scene.render.denoiser);
  ExrOptions exr = finalRenderExrOptions(scene, whole, true);
  exr.presetJson = tiles.front().presetJson;
  writeExr(o.out, whole.film, exr);
  report.wrote(o.out, "exr");
  if (!o.png.empty()) {
    writeFinalPng(o.png, whole, scene);
    report.wrote(o.png, "png");
  }
  report.summary()["tiles"] = tiles.size();
  report.summary()["width"] = width;
  report.summary()["height"] = height;
  report.summary()["samples_per_pixel"] = whole.spp;
  report.summary()["denoised"] = !whole.denoised.empty();
  report.summaryLine("merged " + std::to_string(tiles.size()) + " tiles into " + std::to_string(width) + "x" +
                     std::to_string(height) + ", " + std::to_string(whole.spp) + " spp, wrote " + o.out +
                     (o.png.empty() ? "" : " and " + o.png));
  if (!whole.denoiseError.empty())
    throw GlowError(whole.denoiseError + "; " + o.out + " was written without the denoised image");
}

}  // namespace

void addMergeCommand(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "Put the tiles of glow render --region/--tile back into one frame: the same EXR, bit for bit on every "
      "channel, as rendering the whole frame at once (denoised here when --denoise or the preset asks).");
  cmd->add_option("tiles", o->tiles, "Tile EXRs (glow render --region or --tile)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", o->out, "Output EXR")->required();
  cmd->add_option("--png", o->png, "Also write a tone-mapped PNG");
  cmd->add_flag("--denoise", o->denoise, "Denoise the merged frame (also when the preset's render.denoise is set)");
  auto common = addCommonOptions(*cmd);
  cmd->callback([o, common] { runReported("merge", *common, [&](Report& r) { run(*o, r); }); });
}

}  // namespace glow::cli
