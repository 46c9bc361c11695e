#include "common_options.h"

#include "common/cli_values.h"
#include "number_options.h"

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

int64_t RenderQualityOptions::apply(Scene& scene) const {
  if (!resolution.empty()) {
    const app::Size2 size = *app::parseSize(resolution, 1, 16384);  // checked by the parser
    scene.render.width = size.width;
    scene.render.height = size.height;
  }
  const int64_t target = spp ? *spp : (seconds ? (int64_t{1} << 20) : scene.render.spp);
  scene.render.spp = target;
  return target;
}

void addRenderQualityOptions(CLI::App& cmd, RenderQualityOptions& o) {
  cmd.add_option("--spp", o.spp, "Samples per pixel (default: the preset's render.spp)")
      ->transform(countIn(1, double(int64_t(1) << 20)));
  cmd.add_option("--time", o.seconds, "Stop after this many seconds (with --spp: whichever comes first)")
      ->check(numberIn(0.0, 1e9, true));
  cmd.add_option("--resolution", o.resolution, "Film size WxH (default: the preset's)")
      ->check(app::sizeValidator(1, 16384));
}

}  // namespace glow::cli
