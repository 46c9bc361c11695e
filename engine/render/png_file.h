#pragma once
// PNG through libpng, in memory: the writer's bytes go to disk through io/atomic_file.h's
// TemporaryFile (checked writes, signals, atomic rename), and the reader takes a file the caller
// has checked is a regular one. What glow writes is 8-bit RGB; what it reads (environment
// images) is any PNG, as RGB.
#include <cstdint>
#include <string>
#include <vector>

namespace glow {

struct PngEncoding {
  std::string software;  // the tEXt "Software" entry
  bool srgb = false;     // an sRGB chunk: the values are sRGB display-referred
};

// An 8-bit RGB image, rows from the top, as PNG bytes. Throws GlowError when libpng fails.
std::vector<char> encodePng(int width, int height, const uint8_t* rgb, const PngEncoding& encoding);

// A PNG's pixels as RGB in [0, 1] (grey repeated, palette expanded, alpha dropped), and what its
// chunks say about the encoding.
struct DecodedPng {
  int width = 0, height = 0;
  int bitDepth = 8;          // of the file's samples (1..16)
  std::vector<float> rgb;    // 3 per pixel, rows from the top
  bool srgbChunk = false;    // an sRGB chunk
  double fileGamma = 0.0;    // the gAMA chunk's exponent (1.0: linear), 0 when absent
};
// Throws GlowError naming `path` (a malformed file, too big for memory).
DecodedPng decodePng(const std::string& path);

}  // namespace glow
