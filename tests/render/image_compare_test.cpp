// The A/B comparisons of render/image_compare.h against images whose answer is known.
#include <gtest/gtest.h>

#include "core/colormap.h"
#include "core/error.h"
#include "render/image_compare.h"

namespace glow {
namespace {

// A width x 1 ramp: pixel x has every channel `start + step * x`.
DisplayImage ramp(int width, int start, int step) {
  DisplayImage image{width, 1, std::vector<unsigned char>(size_t(width) * 3)};
  for (int x = 0; x < width; ++x)
    for (int c = 0; c < 3; ++c) image.rgb[3 * x + c] = static_cast<unsigned char>(start + step * x);
  return image;
}

TEST(ImageCompare, TheSplitTakesAUpToTheDividerColumnAndBFromIt) {
  const DisplayImage a = ramp(10, 0, 1), b = ramp(10, 100, 1);
  for (const double divider : {0.0, 0.26, 0.5, 1.0}) {
    const DisplayImage s = splitImage(a, b, divider);
    const int column = int(std::lround(divider * 10));
    for (int x = 0; x < 10; ++x) EXPECT_EQ(s.rgb[3 * x + 1], x < column ? a.rgb[3 * x] : b.rgb[3 * x]) << divider << " " << x;
  }
  EXPECT_EQ(splitImage(a, b, -3.0).rgb, b.rgb) << "the divider is clamped to the image";
  EXPECT_EQ(splitImage(a, b, 7.0).rgb, a.rgb);
}

TEST(ImageCompare, TheDifferenceIsTheLargestChannelThroughViridisWithAGain) {
  DisplayImage a = ramp(3, 0, 0), b = ramp(3, 0, 0);
  b.rgb[3 * 1 + 2] = 51;   // pixel 1: only blue differs, by 51/255 = 0.2
  b.rgb[3 * 2 + 0] = 255;  // pixel 2: red by full scale
  auto expect = [](const DisplayImage& d, int x, double t) {
    const Vec3 v = viridis(t);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(d.rgb[3 * x + c], 255 * v[c], 0.5) << "pixel " << x << " channel " << c;
  };
  const DisplayImage one = differenceImage(a, b, 1.0);
  expect(one, 0, 0.0);
  expect(one, 1, 0.2);
  expect(one, 2, 1.0);
  const DisplayImage four = differenceImage(a, b, 4.0);
  expect(four, 1, 0.8);
  expect(four, 2, 1.0);  // clamped at the top of the scale
  EXPECT_DOUBLE_EQ(maxDifference(a, b), 1.0);
  EXPECT_DOUBLE_EQ(maxDifference(a, a), 0.0);
}

TEST(ImageCompare, ImagesOfDifferentSizesAreRefusedWithBothSizes) {
  try {
    differenceImage(ramp(4, 0, 1), ramp(5, 0, 1), 1.0);
    FAIL() << "no error";
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("4x1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("5x1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(splitImage(ramp(4, 0, 1), ramp(5, 0, 1), 0.5), GlowError);
}

TEST(ImageCompare, APreviewPassIsTheSameFrameAtAQuarterOfTheSize) {
  const DisplayImage full = ramp(8, 0, 10), preview = ramp(2, 0, 40);
  EXPECT_TRUE(sameFrame(DisplayImage{320, 180, {}}, DisplayImage{80, 45, {}}));
  EXPECT_TRUE(sameFrame(DisplayImage{321, 181, {}}, DisplayImage{80, 45, {}}));
  EXPECT_FALSE(sameFrame(DisplayImage{320, 180, {}}, DisplayImage{80, 60, {}}));
  // Nearest: each preview pixel covers four full-size columns.
  const DisplayImage up = nearestResized(preview, 8, 1);
  for (int x = 0; x < 8; ++x) EXPECT_EQ(up.rgb[3 * x], x < 4 ? 0 : 40) << x;
  EXPECT_EQ(nearestResized(full, 8, 1).rgb, full.rgb) << "the same size is a copy";
}

}  // namespace
}  // namespace glow
