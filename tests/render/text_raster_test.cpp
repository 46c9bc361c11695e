// Contact-sheet text through FreeType (render/text_raster.h): widths add up glyph by glyph and
// follow the letters' shapes, the ink lies within the line's box and the advance width, centring
// puts the same ink either side of x, and the same text gives the same pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "render/text_raster.h"

namespace glow {
namespace {

struct Ink {
  int minX = 1 << 30, maxX = -1, minY = 1 << 30, maxY = -1;
  long total = 0;
};

Ink inkOf(const std::vector<unsigned char>& rgb, int w, int h) {
  Ink ink;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char v = rgb[3 * (static_cast<size_t>(y) * w + x)];
      if (v == 0) continue;
      ink.total += v;
      ink.minX = std::min(ink.minX, x), ink.maxX = std::max(ink.maxX, x);
      ink.minY = std::min(ink.minY, y), ink.maxY = std::max(ink.maxY, y);
    }
  return ink;
}

TEST(TextRaster, WidthsAddUpAndFollowTheLetters) {
  EXPECT_EQ(textWidth("", 14), 0);
  EXPECT_EQ(textWidth("alpha0 = 200", 14), textWidth("alpha0", 14) + textWidth(" = 200", 14));  // no kerning
  EXPECT_GT(textWidth("WWWW", 14), textWidth("iiii", 14));
  EXPECT_GT(textWidth("alpha", 28), textWidth("alpha", 14));
  EXPECT_GT(textWidth("\xce\xb1", 14), 0);  // U+03B1 alpha, in UTF-8
}

TEST(TextRaster, InkStaysInItsBoxCentresOnXAndRepeats) {
  const int w = 200, h = 40;
  const float white[3] = {1.0f, 1.0f, 1.0f};
  std::vector<unsigned char> left(3 * w * h, 0), centred(3 * w * h, 0), again(3 * w * h, 0);
  drawText({left.data(), w, h}, "Neon 0.3 m", 10, 5, 16, white, false);
  const Ink a = inkOf(left, w, h);
  ASSERT_GT(a.total, 0);
  EXPECT_GE(a.minX, 10);
  EXPECT_LE(a.maxX, 10 + textWidth("Neon 0.3 m", 16));
  EXPECT_GE(a.minY, 5);
  EXPECT_LE(a.maxY, 5 + 20);  // a 16-pixel font's line: ascent and descent
  drawText({centred.data(), w, h}, "Neon 0.3 m", 100, 5, 16, white, true);
  const Ink c = inkOf(centred, w, h);
  EXPECT_EQ(c.total, a.total);  // the same glyphs, moved
  EXPECT_NEAR((c.minX + c.maxX) / 2.0, 100.0, 3.0);
  drawText({again.data(), w, h}, "Neon 0.3 m", 10, 5, 16, white, false);
  EXPECT_EQ(again, left);
  // Cut at the image's edges, never written outside it.
  std::vector<unsigned char> tiny(3 * 8 * 8, 0);
  drawText({tiny.data(), 8, 8}, "WWWWWW", -3, -4, 16, white, false);
  EXPECT_GT(inkOf(tiny, 8, 8).total, 0);
}

}  // namespace
}  // namespace glow
