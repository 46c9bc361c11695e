#include "render/contact_sheet.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "render/text_raster.h"

namespace glow {

namespace {

constexpr int kMargin = 16, kGap = 10, kPad = 6;
constexpr int kTitleSize = 22, kAxisSize = 16, kLabelSize = 14;
constexpr int kLabelStrip = kLabelSize + 2 * kPad;
constexpr unsigned char kBackground[3] = {28, 28, 30}, kEmptyCell[3] = {70, 70, 74};
constexpr float kTextColour[3] = {0.93f, 0.93f, 0.93f}, kDimText[3] = {0.65f, 0.72f, 0.85f};

// The text cut to fit `width` pixels ("..." at the end when it had to be cut).
std::string fitted(const std::string& text, int size, int width) {
  if (textWidth(text, size) <= width) return text;
  std::string cut = text;
  while (!cut.empty() && textWidth(cut + "...", size) > width) cut.pop_back();
  return cut + "...";
}

// A whole-number scale: down by `down` (box filter), then up by `up`.
struct Scale {
  int down = 1, up = 1;
  int width(const DisplayImage& image) const { return (image.width + down - 1) / down * up; }
  int height(const DisplayImage& image) const { return (image.height + down - 1) / down * up; }
};

Scale scaleFor(const DisplayImage& image, int minWidth, int maxWidth) {
  Scale s;
  if (image.width > maxWidth) s.down = (image.width + maxWidth - 1) / maxWidth;
  else if (image.width < minWidth) s.up = std::max(1, std::min((minWidth + image.width - 1) / image.width, maxWidth / image.width));
  return s;
}

class Canvas {
 public:
  Canvas(int width, int height) : image_{width, height, std::vector<unsigned char>(3 * size_t(width) * height), {}} {
    for (size_t i = 0; i < image_.rgb.size(); ++i) image_.rgb[i] = kBackground[i % 3];
  }
  void fill(int x0, int y0, int x1, int y1, const unsigned char rgb[3]) {
    for (int y = std::max(0, y0); y < std::min(y1, image_.height); ++y)
      for (int x = std::max(0, x0); x < std::min(x1, image_.width); ++x)
        for (int c = 0; c < 3; ++c) image_.rgb[3 * (size_t(y) * image_.width + x) + c] = rgb[c];
  }
  // `src` scaled by `scale` (down: box filter; up: each pixel a square), its top-left at (x, y).
  void blit(const DisplayImage& src, const Scale& scale, int x, int y) {
    const int k = scale.down, w = (src.width + k - 1) / k, h = (src.height + k - 1) / k;
    for (int ty = 0; ty < h; ++ty)
      for (int tx = 0; tx < w; ++tx) {
        int sum[3] = {0, 0, 0}, n = 0;
        for (int sy = ty * k; sy < std::min(src.height, ty * k + k); ++sy)
          for (int sx = tx * k; sx < std::min(src.width, tx * k + k); ++sx, ++n)
            for (int c = 0; c < 3; ++c) sum[c] += src.rgb[3 * (size_t(sy) * src.width + sx) + c];
        unsigned char rgb[3];
        for (int c = 0; c < 3; ++c) rgb[c] = static_cast<unsigned char>((sum[c] + n / 2) / n);
        fill(x + tx * scale.up, y + ty * scale.up, x + (tx + 1) * scale.up, y + (ty + 1) * scale.up, rgb);
      }
  }
  // Text centred on x (or left-aligned at x), its top at y, cut to `width`.
  void text(const std::string& text, int x, int y, int size, int width, bool centred, const float colour[3]) {
    if (text.empty()) return;
    drawText({image_.rgb.data(), image_.width, image_.height}, fitted(text, size, width), x, y, size, colour, centred);
  }
  DisplayImage take() { return std::move(image_); }

 private:
  DisplayImage image_;
};

// Everything about where things go, computed once for composing and for hit-testing.
struct Layout {
  bool headers = false;  // row and column headers (two or more product axes)
  int columns = 0, rows = 0;
  int cellWidth = 0, cellHeight = 0;
  int rowHeaderWidth = 0;
  int gridX = 0, gridY = 0;  // top-left of the first cell
  int width = 0, height = 0;
  int titleY = 0, axesY = 0, columnTitleY = 0, columnLabelY = 0;
  int labelLines = 1, labelHeight = kLabelStrip;
  std::vector<std::string> rowLabels;
  std::string rowTitle;
  std::vector<int> column, row;  // of each cell
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    out.push_back(text.substr(start, end - start));
  out.push_back(text.substr(start));
  return out;
}

Layout layOut(const ContactSheet& sheet) {
  Layout L;
  const size_t n = sheet.cells.size();
  L.headers = sheet.product && sheet.axes.size() >= 2;
  for (const ContactSheetCell& c : sheet.cells) {
    if (c.image.width < 1) continue;
    const Scale scale = scaleFor(c.image, sheet.minCellWidth, sheet.maxCellWidth);
    L.cellWidth = std::max(L.cellWidth, scale.width(c.image));
    L.cellHeight = std::max(L.cellHeight, scale.height(c.image));
  }
  if (L.cellWidth == 0) {  // no image yet (the editor's sheet before the first cell)
    L.cellWidth = std::max(sheet.minCellWidth, 96);
    L.cellHeight = L.cellWidth * 9 / 16;
  }
  L.cellWidth = std::max(L.cellWidth, 96);  // room for a label
  for (const ContactSheetCell& c : sheet.cells)
    L.labelLines = std::max(L.labelLines, static_cast<int>(lines(c.label).size()));
  L.labelHeight = L.labelLines * (kLabelSize + 3) + 2 * kPad;
  if (L.headers) {
    const size_t last = sheet.axes.size() - 1;
    L.columns = static_cast<int>(sheet.axes[last].valueLabels.size());
    L.rows = 1;
    for (size_t a = 0; a < last; ++a) L.rows *= static_cast<int>(sheet.axes[a].valueLabels.size());
    for (int r = 0; r < L.rows; ++r) {
      std::string label;
      int rest = r;
      std::vector<std::string> parts(last);
      for (size_t a = last; a-- > 0;) {
        const int m = static_cast<int>(sheet.axes[a].valueLabels.size());
        parts[a] = sheet.axes[a].name + "=" + sheet.axes[a].valueLabels[rest % m];
        rest /= m;
      }
      for (const std::string& p : parts) label += (label.empty() ? "" : "\n") + p;
      L.rowLabels.push_back(label);
    }
    for (const std::string& label : L.rowLabels)
      for (const std::string& line : lines(label)) L.rowHeaderWidth = std::max(L.rowHeaderWidth, textWidth(line, kAxisSize));
    L.rowHeaderWidth = std::min(L.rowHeaderWidth + 2 * kPad, 260);
  } else {
    L.columns = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max<size_t>(n, 1))))));
    L.rows = static_cast<int>((n + L.columns - 1) / L.columns);
  }
  const int lineAxes = static_cast<int>(sheet.axes.size());
  L.titleY = kMargin;
  L.axesY = L.titleY + kTitleSize + kPad;
  L.columnTitleY = L.axesY + lineAxes * (kLabelSize + 4) + kPad;
  L.columnLabelY = L.columnTitleY + (L.headers ? kAxisSize + kPad : 0);
  L.gridX = kMargin + L.rowHeaderWidth;
  L.gridY = L.columnLabelY + (L.headers ? kAxisSize + kPad : 0);
  L.width = L.gridX + L.columns * (L.cellWidth + kGap) - kGap + kMargin;
  L.height = L.gridY + std::max(1, L.rows) * (L.cellHeight + L.labelHeight + kGap) - kGap + kMargin;
  // Wide enough for the title and the axes' titles on one line each.
  int textWidth_ = textWidth(sheet.title, kTitleSize);
  for (const ContactSheetAxis& a : sheet.axes) textWidth_ = std::max(textWidth_, textWidth(a.title, kLabelSize));
  L.width = std::max({L.width, 480, textWidth_ + 2 * kMargin});
  for (size_t p = 0; p < n; ++p) {
    const ContactSheetCell& c = sheet.cells[p];
    if (L.headers && c.coordinates.size() == sheet.axes.size()) {
      int r = 0;
      for (size_t a = 0; a + 1 < sheet.axes.size(); ++a)
        r = r * static_cast<int>(sheet.axes[a].valueLabels.size()) + static_cast<int>(c.coordinates[a]);
      L.column.push_back(static_cast<int>(c.coordinates.back()));
      L.row.push_back(r);
    } else {
      L.column.push_back(static_cast<int>(p % L.columns));
      L.row.push_back(static_cast<int>(p / L.columns));
    }
  }
  return L;
}

std::array<int, 4> cellRect(const Layout& L, size_t p) {
  const int x = L.gridX + L.column[p] * (L.cellWidth + kGap);
  const int y = L.gridY + L.row[p] * (L.cellHeight + L.labelHeight + kGap);
  return {x, y, x + L.cellWidth, y + L.cellHeight};
}

}  // namespace

ContactSheetGeometry contactSheetGeometry(const ContactSheet& sheet) {
  const Layout L = layOut(sheet);
  ContactSheetGeometry g{L.columns, L.rows, L.cellWidth, L.cellHeight, {}};
  for (size_t p = 0; p < sheet.cells.size(); ++p) g.cellRects.push_back(cellRect(L, p));
  return g;
}

DisplayImage composeContactSheet(const ContactSheet& sheet) {
  const Layout L = layOut(sheet);
  Canvas canvas(L.width, L.height);
  const int inner = L.width - 2 * kMargin;
  canvas.text(sheet.title, kMargin, L.titleY, kTitleSize, inner, false, kTextColour);
  for (size_t a = 0; a < sheet.axes.size(); ++a)
    canvas.text(sheet.axes[a].title, kMargin, L.axesY + static_cast<int>(a) * (kLabelSize + 4), kLabelSize, inner,
                false, kDimText);
  if (L.headers) {
    const ContactSheetAxis& columnAxis = sheet.axes.back();
    const int gridWidth = L.columns * (L.cellWidth + kGap) - kGap;
    canvas.text("columns: " + columnAxis.name, L.gridX + gridWidth / 2, L.columnTitleY, kAxisSize, gridWidth, true,
                kDimText);
    for (int c = 0; c < L.columns; ++c)
      canvas.text(columnAxis.valueLabels[c], L.gridX + c * (L.cellWidth + kGap) + L.cellWidth / 2, L.columnLabelY,
                  kAxisSize, L.cellWidth, true, kTextColour);
    std::string rowNames;
    for (size_t a = 0; a + 1 < sheet.axes.size(); ++a) rowNames += (a ? ", " : "") + sheet.axes[a].name;
    canvas.text("rows: " + rowNames, kMargin, L.columnLabelY, kAxisSize, L.rowHeaderWidth - kPad, false, kDimText);
    for (int r = 0; r < L.rows; ++r) {
      const int y = L.gridY + r * (L.cellHeight + L.labelHeight + kGap);
      const std::vector<std::string> rowLines = lines(L.rowLabels[r]);
      const int count = static_cast<int>(rowLines.size());
      for (int i = 0; i < count; ++i)
        canvas.text(rowLines[i], kMargin, y + L.cellHeight / 2 - count * (kAxisSize + 4) / 2 + i * (kAxisSize + 4),
                    kAxisSize, L.rowHeaderWidth - kPad, false, kTextColour);
    }
  }
  for (size_t p = 0; p < sheet.cells.size(); ++p) {
    const ContactSheetCell& cell = sheet.cells[p];
    const auto [x0, y0, x1, y1] = cellRect(L, p);
    if (cell.image.width > 0) {
      const Scale scale = scaleFor(cell.image, sheet.minCellWidth, sheet.maxCellWidth);
      canvas.blit(cell.image, scale, x0 + (L.cellWidth - scale.width(cell.image)) / 2,
                  y0 + (L.cellHeight - scale.height(cell.image)) / 2);
    } else {
      canvas.fill(x0, y0, x1, y1, kEmptyCell);
    }
    const std::vector<std::string> labelLines = lines(cell.label);
    for (size_t i = 0; i < labelLines.size(); ++i)
      canvas.text(labelLines[i], x0 + L.cellWidth / 2, y1 + kPad + static_cast<int>(i) * (kLabelSize + 3), kLabelSize,
                  L.cellWidth, true, kTextColour);
  }
  return canvas.take();
}

}  // namespace glow
