#pragma once
// The two 4096-spp renders of the default scene (resources/default.json at 160x90, seeds 1001 and
// 1002) in tests/data, made by scripts/make-denoise-references.sh: the truth that issue 5's
// denoiser criteria are measured against, shared by the test and the benchmark.
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include "io/preset.h"
#include "render/image_output.h"
#include "support/default_scene.h"

namespace glow::test {

inline constexpr int kReferenceWidth = 160, kReferenceHeight = 90;

inline std::string denoiseReferencePath(int seed) {
  return std::string(GLOW_TEST_DATA_DIR) + "/default_scene_160x90_4096spp_seed" + std::to_string(seed) + ".exr";
}

// The default scene at the references' size, with its meshes.
inline LoadedScene referenceScene() { return loadDefaultScene(kReferenceWidth, kReferenceHeight); }

// Empty when `reference` is a render of `scene` (its seed and sample count aside), else what
// to do. This sees a changed default scene; a change to what the renderer computes it cannot
// see: rerun the script after one.
inline std::string staleReference(const ExrFilm& reference, const Scene& scene) {
  Scene stored = parsePreset(reference.presetJson, "reference", scene.base_dir);
  stored.render.seed = scene.render.seed;
  stored.render.spp = scene.render.spp;
  if (reference.film.width == scene.render.width && reference.film.height == scene.render.height &&
      presetToText(stored) == presetToText(scene))
    return {};
  return "the reference renders are not of resources/default.json at 160x90: run scripts/make-denoise-references.sh";
}

// Root-mean-square difference over every value (the criteria's RMSE of linear RGB); infinite
// when the sizes differ.
inline double rmse(std::span<const float> image, std::span<const float> truth) {
  if (image.size() != truth.size() || image.empty()) return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (size_t i = 0; i < image.size(); ++i) sum += (double(image[i]) - truth[i]) * (double(image[i]) - truth[i]);
  return std::sqrt(sum / static_cast<double>(image.size()));
}

}  // namespace glow::test
