// The contact sheet's geometry (what the editor's clickable sheet hit-tests against) against the
// composed image itself: every cell rectangle lies inside the sheet, no two overlap, and the
// pixels inside each one are that cell's image, so a click on a cell adopts the point it shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "render/contact_sheet.h"

namespace glow {
namespace {

// A solid image whose colour says which point it is.
DisplayImage solid(int width, int height, size_t point) {
  DisplayImage image{width, height, std::vector<unsigned char>(3 * size_t(width) * height)};
  const std::array<unsigned char, 3> rgb = {static_cast<unsigned char>(40 + 30 * point),
                                            static_cast<unsigned char>(200 - 20 * point), 120};
  for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = rgb[i % 3];
  return image;
}

ContactSheet productSheet(int imageWidth, int imageHeight) {
  ContactSheet sheet;
  sheet.title = "glow wedge: test, 6 points";
  sheet.axes = {{"alpha0", "/discharge/alpha0 = 10,30,100", {"10", "30", "100"}},
                {"integrator", "/discharge/solver/integrator = rk4,exponential", {"rk4", "exponential"}}};
  for (size_t a = 0; a < 3; ++a)
    for (size_t b = 0; b < 2; ++b) {
      const size_t p = a * 2 + b;
      sheet.cells.push_back({solid(imageWidth, imageHeight, p), "alpha0=" + sheet.axes[0].valueLabels[a] +
                                                                     "\nintegrator=" + sheet.axes[1].valueLabels[b],
                             {a, b}});
    }
  return sheet;
}

void expectCellsShowTheirPoints(const ContactSheet& sheet) {
  const DisplayImage composed = composeContactSheet(sheet);
  const ContactSheetGeometry g = contactSheetGeometry(sheet);
  ASSERT_EQ(g.cellRects.size(), sheet.cells.size());
  for (size_t p = 0; p < g.cellRects.size(); ++p) {
    const auto [x0, y0, x1, y1] = g.cellRects[p];
    ASSERT_TRUE(0 <= x0 && x0 < x1 && x1 <= composed.width && 0 <= y0 && y0 < y1 && y1 <= composed.height) << p;
    for (size_t q = 0; q < p; ++q) {
      const auto& o = g.cellRects[q];
      EXPECT_TRUE(x1 <= o[0] || o[2] <= x0 || y1 <= o[1] || o[3] <= y0) << "cells " << q << " and " << p << " overlap";
    }
    // The rectangle's centre shows the cell's own colour (the image is centred in its cell).
    const int cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    const unsigned char* shown = &composed.rgb[3 * (size_t(cy) * composed.width + cx)];
    const unsigned char* own = sheet.cells[p].image.rgb.data();
    EXPECT_EQ(std::vector<unsigned char>(shown, shown + 3), std::vector<unsigned char>(own, own + 3)) << "cell " << p;
  }
}

TEST(ContactSheet, EachCellRectangleShowsItsOwnPoint) {
  expectCellsShowTheirPoints(productSheet(160, 90));  // at its own size
  expectCellsShowTheirPoints(productSheet(960, 540));  // scaled down
  expectCellsShowTheirPoints(productSheet(40, 30));    // scaled up
}

TEST(ContactSheet, AProductSheetHasAColumnPerValueOfTheLastAxis) {
  const ContactSheetGeometry g = contactSheetGeometry(productSheet(160, 90));
  EXPECT_EQ(g.columns, 2);
  EXPECT_EQ(g.rows, 3);
  // Point (a, b) sits in row a, column b: same row, same top; same column, same left.
  EXPECT_EQ(g.cellRects[0][1], g.cellRects[1][1]);
  EXPECT_LT(g.cellRects[0][0], g.cellRects[1][0]);
  EXPECT_EQ(g.cellRects[0][0], g.cellRects[2][0]);
  EXPECT_LT(g.cellRects[0][1], g.cellRects[2][1]);
}

TEST(ContactSheet, AZippedSheetIsAGridInPointOrder) {
  ContactSheet sheet = productSheet(160, 90);
  sheet.product = false;
  expectCellsShowTheirPoints(sheet);
  const ContactSheetGeometry g = contactSheetGeometry(sheet);
  EXPECT_GE(g.columns * g.rows, 6);
  for (size_t p = 1; p < g.cellRects.size(); ++p)  // reading order: left to right, then down
    EXPECT_TRUE(g.cellRects[p][1] > g.cellRects[p - 1][1] ||
                (g.cellRects[p][1] == g.cellRects[p - 1][1] && g.cellRects[p][0] > g.cellRects[p - 1][0]));
}

}  // namespace
}  // namespace glow
