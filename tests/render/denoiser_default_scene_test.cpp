// Issue 5's criteria on the project's default scene, against the committed 4096-spp references
// (tests/support/denoise_references.h). The 16x saving at 16 spp is not met and is measured by
// bench/denoise_quality_bench.cpp instead (docs/denoiser.md says why).
#include <gtest/gtest.h>

#include <string>

#include "render/denoiser.h"
#include "support/denoise_references.h"

namespace glow {
namespace {

// Denoising an already converged render must not raise its error by more than 5%: measured
// against an independent render of the same scene (another seed), the only truth there is.
TEST(DenoiserOnTheDefaultScene, RaisesTheErrorOfAConvergedRenderByAtMostFivePercent) {
  const LoadedScene scene = test::referenceScene();
  const ExrFilm truth = readExr(test::denoiseReferencePath(1001));
  const ExrFilm converged = readExr(test::denoiseReferencePath(1002));
  for (const ExrFilm* r : {&truth, &converged}) ASSERT_EQ(test::staleReference(*r, scene.scene), "");
  const double raw = test::rmse(converged.film.beauty, truth.film.beauty);
  const double denoised = test::rmse(denoise(denoiserInput(converged.film)).rgb, truth.film.beauty);
  RecordProperty("rmse_raw", std::to_string(raw));
  RecordProperty("rmse_denoised", std::to_string(denoised));
  EXPECT_LE(denoised, 1.05 * raw);
}

}  // namespace
}  // namespace glow
