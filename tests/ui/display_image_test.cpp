// The viewport's display transform (viewport/display_image.h) against render/tonemap.h's
// toneMap, the one the PNG export uses: within one 8-bit level for every curve and exposure,
// black for what must never show as light, and the denoised beauty only when there is one.
#include "viewport/display_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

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

TEST(DisplayImage, MatchesTheToneCurveWithinOneLevelAtEveryExposure) {
  const LiveFrame frame = rampFrame();
  const FilmBuffers& f = *frame.film;
  for (ToneCurve curve : {ToneCurve::Linear, ToneCurve::AcesFitted})
    for (double exposure : {0.25, 1.0, 2.5}) {
      const std::vector<uint8_t> rgba = displayPixels(frame, DisplayBuffer::Beauty, curve, exposure);
      ASSERT_EQ(rgba.size(), size_t(f.width) * 4);
      int worst = 0;
      for (int x = 0; x + 3 < f.width; ++x) {  // the ramp (finite, >= 0)
        const Rgb radiance(f.beauty[3 * x] * exposure, f.beauty[3 * x + 1] * exposure, f.beauty[3 * x + 2] * exposure);
        const Rgb expected = toneMap(radiance, curve);
        for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(rgba[4 * x + k]) - exactLevel(expected[k])));
        EXPECT_EQ(rgba[4 * x + 3], 255);
      }
      EXPECT_LE(worst, 1) << "curve " << int(curve) << ", exposure " << exposure;
      for (int x = f.width - 3; x < f.width; ++x)  // 0, a negative, a NaN: black
        for (int k = 0; k < 3; ++k) EXPECT_EQ(rgba[4 * x + k], 0) << "pixel " << x;
    }
  // Exposure is applied before the curve: twice the exposure of half the radiance is the same.
  LiveFrame half = frame;
  FilmBuffers halved = *frame.film;
  for (float& v : halved.beauty) v *= 0.5f;
  half.film = std::make_shared<const FilmBuffers>(halved);
  EXPECT_EQ(displayPixels(half, DisplayBuffer::Beauty, ToneCurve::AcesFitted, 2.0),
            displayPixels(frame, DisplayBuffer::Beauty, ToneCurve::AcesFitted, 1.0));
}

TEST(DisplayImage, ShowsTheDenoisedBeautyOnlyWhenTheFrameHasOne) {
  LiveFrame frame = rampFrame();
  const auto beauty = displayPixels(frame, DisplayBuffer::Beauty, ToneCurve::AcesFitted, 1.0);
  EXPECT_EQ(displayPixels(frame, DisplayBuffer::Denoised, ToneCurve::AcesFitted, 1.0), beauty)
      << "without a denoised image the viewport shows the beauty";
  frame.denoised = std::make_shared<const std::vector<float>>(frame.film->beauty.size(), 0.18f);
  const auto denoised = displayPixels(frame, DisplayBuffer::Denoised, ToneCurve::AcesFitted, 1.0);
  const int grey = exactLevel(toneMap(Rgb(0.18), ToneCurve::AcesFitted).x);
  for (size_t i = 0; i < denoised.size(); i += 4) ASSERT_NEAR(denoised[i], grey, 1);
}

}  // namespace
}  // namespace glow::ui
