// The viewport's display transform (viewport/display_image.h): exposure, then the OpenColorIO
// display/view the quick-look PNG uses (render/colour_config.h). Checked against the sRGB curve
// itself for the built-in "Standard" view (within one 8-bit level at every exposure), for the
// filmic default against what a filmic curve must do (monotonic, darker than sRGB at mid-grey,
// reaching white), black for what must never show as light, and the denoised beauty only when
// there is one.
#include "viewport/display_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/srgb.h"

namespace glow::ui {
namespace {

// One row of beauty values from 1e-5 to 40, log-spaced, then 0, a negative and a NaN.
LiveFrame rampFrame() {
  std::vector<float> values;
  for (int i = 0; i <= 400; ++i) values.push_back(float(1e-5 * std::pow(4e6, i / 400.0)));
  values.insert(values.end(), {0.0f, -0.5f, std::numeric_limits<float>::quiet_NaN()});
  FilmBuffers film;
  film.width = int(values.size());
  film.height = 1;
  for (float v : values) film.beauty.insert(film.beauty.end(), {v, 0.5f * v, 0.25f * v});
  LiveFrame frame;
  frame.film = std::make_shared<const FilmBuffers>(film);
  return frame;
}

int exactLevel(double display) { return int(std::lround(255.0 * std::clamp(display, 0.0, 1.0))); }

DisplayTransform builtinView(const std::string& view) { return ColourConfig::builtin()->displayTransform("sRGB", view); }

TEST(DisplayImage, TheStandardViewIsTheSrgbCurveWithinOneLevelAtEveryExposure) {
  const LiveFrame frame = rampFrame();
  const FilmBuffers& f = *frame.film;
  const DisplayTransform standard = builtinView("Standard");
  for (double exposure : {0.25, 1.0, 2.5}) {
    const std::vector<uint8_t> rgba = displayPixels(frame, DisplayBuffer::Beauty, standard, exposure);
    ASSERT_EQ(rgba.size(), size_t(f.width) * 4);
    int worst = 0;
    for (int x = 0; x + 3 < f.width; ++x) {  // the ramp (finite, >= 0)
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs(int(rgba[4 * x + k]) - exactLevel(srgbEncode(f.beauty[3 * x + k] * exposure))));
      EXPECT_EQ(rgba[4 * x + 3], 255);
    }
    EXPECT_LE(worst, 1) << "exposure " << exposure;
  }
}

TEST(DisplayImage, TheFilmicDefaultIsMonotonicDarkerThanSrgbAtMidGreyAndReachesWhite) {
  const LiveFrame frame = rampFrame();
  const FilmBuffers& f = *frame.film;
  const DisplayTransform filmic = ColourConfig::builtin()->displayTransform("", "");  // ACES 1.0 - SDR Video
  const std::vector<uint8_t> rgba = displayPixels(frame, DisplayBuffer::Beauty, filmic, 1.0);
  for (int x = 1; x + 3 < f.width; ++x) EXPECT_GE(rgba[4 * x], rgba[4 * (x - 1)]) << "pixel " << x;
  EXPECT_GE(rgba[4 * (f.width - 4)], 250) << "40 times mid-grey is (nearly) white";
  FilmBuffers grey = *frame.film;
  grey.width = 1;
  grey.beauty = {0.18f, 0.18f, 0.18f};
  LiveFrame one;
  one.film = std::make_shared<const FilmBuffers>(grey);
  EXPECT_LT(displayPixels(one, DisplayBuffer::Beauty, filmic, 1.0)[0], exactLevel(srgbEncode(0.18)));
}

TEST(DisplayImage, ZeroNegativeAndNanAreBlackAndExposureComesBeforeTheView) {
  const LiveFrame frame = rampFrame();
  const FilmBuffers& f = *frame.film;
  for (const char* view : {"ACES 1.0 - SDR Video", "Standard"}) {
    SCOPED_TRACE(view);
    const std::vector<uint8_t> rgba = displayPixels(frame, DisplayBuffer::Beauty, builtinView(view), 1.0);
    for (int x = f.width - 3; x < f.width; ++x)  // 0, a negative, a NaN: black
      for (int k = 0; k < 3; ++k) EXPECT_EQ(rgba[4 * x + k], 0) << "pixel " << x;
  }
  // Twice the exposure of half the radiance is the same picture.
  LiveFrame half = frame;
  FilmBuffers halved = *frame.film;
  for (float& v : halved.beauty) v *= 0.5f;
  half.film = std::make_shared<const FilmBuffers>(halved);
  const DisplayTransform filmic = builtinView("ACES 1.0 - SDR Video");
  EXPECT_EQ(displayPixels(half, DisplayBuffer::Beauty, filmic, 2.0), displayPixels(frame, DisplayBuffer::Beauty, filmic, 1.0));
}

TEST(DisplayImage, ShowsTheDenoisedBeautyOnlyWhenTheFrameHasOne) {
  const DisplayTransform standard = builtinView("Standard");
  LiveFrame frame = rampFrame();
  const auto beauty = displayPixels(frame, DisplayBuffer::Beauty, standard, 1.0);
  EXPECT_EQ(displayPixels(frame, DisplayBuffer::Denoised, standard, 1.0), beauty)
      << "without a denoised image the viewport shows the beauty";
  frame.denoised = std::make_shared<const std::vector<float>>(frame.film->beauty.size(), 0.18f);
  const auto denoised = displayPixels(frame, DisplayBuffer::Denoised, standard, 1.0);
  const int grey = exactLevel(srgbEncode(0.18));
  for (size_t i = 0; i < denoised.size(); i += 4) ASSERT_NEAR(denoised[i], grey, 1);
}

}  // namespace
}  // namespace glow::ui
