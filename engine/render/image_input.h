#pragma once
// Reading a scene's images (the environment's lat-long today, textures later): OpenEXR through
// OpenEXR, Radiance RGBE (.hdr, .pic) by its own reader, PNG through libpng, told apart by their
// first bytes, not the name. These are the formats skies come in; anything else is refused with
// the formats named, rather than read by a library that loads two hundred others at start-up
// (issue 15: glow --help loaded 262 shared libraries through OpenImageIO).
#include <string>
#include <vector>

namespace glow {

struct InputImage {
  int width = 0, height = 0;
  std::vector<float> rgb;     // 3 per pixel, rows from the top; grey repeated, alpha dropped
  bool floatingPoint = true;  // float or half samples (EXR, RGBE), not integer codes (PNG)
  // What the file says its colour space is, in OpenImageIO's words: "sRGB" or "Linear" from a
  // PNG's sRGB or gAMA chunk; "" when it says nothing (EXR and RGBE are scene-linear by convention).
  std::string colourSpace;
};

// `path` must be a regular file (the caller checks it: a FIFO would block the reader). Throws
// GlowError naming the file: unknown format, malformed data, too big for memory.
InputImage readImageFile(const std::string& path);

}  // namespace glow
