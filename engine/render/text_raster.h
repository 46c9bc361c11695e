#pragma once
// Text for the contact sheets' labels, rasterised with FreeType in DejaVu Sans (Debian's
// fonts-dejavu-core): anti-aliased glyphs at a pixel size, blended over 8-bit RGB. The same text
// gives the same pixels on every run (no hinting state, no system font lookup).
#include <string>

namespace glow {

// The advance width of `text` (UTF-8) at `pixelSize`, in pixels. Throws GlowError when the font
// cannot be loaded, naming the file and the package that has it.
int textWidth(const std::string& text, int pixelSize);

// An 8-bit RGB image to draw into: `rgb` holds 3 * width * height bytes, rows from the top.
struct TextTarget {
  unsigned char* rgb;
  int width, height;
};

// Draws `text` with the top of its line (the font's ascent) at `top` and its start at `x`
// (centred: its middle at `x`), in `colour` (0..1 per channel); pixels outside the image are cut.
void drawText(TextTarget target, const std::string& text, int x, int top, int pixelSize, const float colour[3],
              bool centred);

}  // namespace glow
