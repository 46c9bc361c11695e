#pragma once
// A contact sheet: the tone-mapped images of a wedge in a grid, each cell labelled with its
// values, under a title and the axes' titles, as one 8-bit image (`glow wedge`'s sheet.png and
// the editor's exported sheet). With two or more product axes, columns are the last axis and
// rows the others, and the values head each column and row; otherwise the cells fill rows of
// about sqrt(N). Text is rasterised with FreeType (render/text_raster.h: DejaVu Sans,
// Debian's fonts-dejavu-core). A pure function of its input: the same bytes on every run.
#include <array>
#include <string>
#include <vector>

#include "render/image_output.h"

namespace glow {

struct ContactSheetAxis {
  std::string name;                      // "alpha0"
  std::string title;                     // "/discharge/alpha0 = log:1:1000:16"
  std::vector<std::string> valueLabels;  // "10", one per value
};

struct ContactSheetCell {
  DisplayImage image;                // any size; scaled to fit a cell
  std::string label;                 // one line per axis: "alpha0=10\nintegrator=rk4"
  std::vector<size_t> coordinates;   // the value index on each axis
};

struct ContactSheet {
  std::string title;
  std::vector<ContactSheetAxis> axes;
  bool product = true;  // Cartesian product (row and column headers) or zip (a plain grid)
  std::vector<ContactSheetCell> cells;  // in point order; a missing image is drawn as a grey cell
  int maxCellWidth = 320;  // larger images are scaled down by a whole factor (box filter)
  int minCellWidth = 160;  // smaller ones are scaled up by a whole factor (pixels kept square)
};

// Throws GlowError when the font cannot be found (install fonts-dejavu-core).
DisplayImage composeContactSheet(const ContactSheet& sheet);

// Where a cell of the composed sheet lies, for the editor's clickable sheet: its rectangle.
struct ContactSheetGeometry {
  int columns = 0, rows = 0;
  int cellWidth = 0, cellHeight = 0;  // the image part of a cell
  std::vector<std::array<int, 4>> cellRects;  // x0, y0, x1, y1 of each cell's image, in point order
};
ContactSheetGeometry contactSheetGeometry(const ContactSheet& sheet);

}  // namespace glow
