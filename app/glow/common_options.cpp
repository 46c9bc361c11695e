#include "common_options.h"

#include <sstream>

namespace glow::cli {

std::vector<PresetEdit> PresetEditOptions::edits() const {
  std::vector<PresetEdit> out;
  for (const std::string& a : assignments) out.push_back(parsePresetEdit(a));
  return out;
}

void addPresetEditOption(CLI::App& cmd, PresetEditOptions& options) {
  cmd.add_option("--set", options.assignments,
                 "Edit the preset: POINTER=VALUE with a JSON pointer, e.g. /discharge/alpha0=30 or "
                 "/discharge/solver/integrator=rk4 (repeatable; validated like a load)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

namespace {

void applyResolution(const std::string& text, RenderSettings& r) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra) || w < 1 || h < 1 || w > 16384 || h > 16384)
    throw GlowError("--resolution: expected WxH with W and H in [1, 16384], got \"" + text + "\"");
  r.width = w;
  r.height = h;
}

}  // namespace

int64_t RenderQualityOptions::apply(Scene& scene) const {
  if (!resolution.empty()) applyResolution(resolution, scene.render);
  const int64_t target = spp ? *spp : (seconds ? (int64_t{1} << 20) : scene.render.spp);
  scene.render.spp = target;
  return target;
}

void addRenderQualityOptions(CLI::App& cmd, RenderQualityOptions& o) {
  cmd.add_option("--spp", o.spp, "Samples per pixel (default: the preset's render.spp)")
      ->check(CLI::Range(int64_t(1), int64_t(1) << 20));
  cmd.add_option("--time", o.seconds, "Stop after this many seconds (with --spp: whichever comes first)")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--resolution", o.resolution, "Film size WxH (default: the preset's)");
}

}  // namespace glow::cli
