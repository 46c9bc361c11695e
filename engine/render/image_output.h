#pragma once
// Writing a film to disk (DESIGN.md "Files"): one multi-channel OpenEXR with the beauty and all
// feature buffers plus the preset that made it, and a tone-mapped PNG for a quick look. Both are
// written to a temporary file beside the target and renamed over it only when complete
// (io/atomic_file.h), so a failed write (bad path, full disk) throws a GlowError naming the file
// and leaves nothing under the final name.
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/film.h"
#include "render/tonemap.h"

namespace glow {

// Where an image sits in its frame: OpenEXR's data window at (x, y), the film's size, inside a
// display window of fullWidth x fullHeight from (0, 0). fullWidth == 0: the film is the frame.
struct ExrWindow {
  int x = 0, y = 0, fullWidth = 0, fullHeight = 0;
  bool operator==(const ExrWindow&) const = default;
};

struct ExrOptions {
  double exposureScale = 1.0;  // applied to beauty and denoised, squared to the variance
  std::string presetJson;      // stored as the "glow:preset" string attribute
  // Extra string attributes ("glow:..." keys), e.g. render statistics.
  std::vector<std::pair<std::string, std::string>> attributes;
  // Denoised RGB (3 floats per pixel), written as denoised.R/G/B when not empty.
  std::span<const float> denoised;
  ExrWindow window;  // a tile of a larger frame (glow render --region)
  // Whether the header says when the file was written (OpenEXR's capDate). A wedge's points
  // leave it empty, so the same point gives the same bytes on every run and every shard.
  bool stampDate = true;
};

// Channels, in order: R G B A, albedo.R/G/B, normal.X/Y/Z, depth.Z, variance (MODEL.md section
// 4's buffers), then the light-path split: emission.R/G/B, emission.variance, scattered.variance,
// surface.albedo.R/G/B, surface.normal.X/Y/Z, surface.depth.Z; then samplecount
// [, denoised.R/G/B]. All 32-bit float, ZIP-compressed.
void writeExr(const std::string& path, const FilmBuffers& film, const ExrOptions& options);

// An EXR written by writeExr, read back: the film's buffers in the file's units (the exposure
// stays applied) and the preset it stores. Throws GlowError naming the file and a missing channel.
struct ExrFilm {
  FilmBuffers film;
  std::string presetJson;
  std::vector<float> denoised;  // denoised.R/G/B when the file has them, else empty
  ExrWindow window;             // fullWidth/fullHeight are the frame's (the film's own when whole)
  // The file's "glow:..." string attributes other than the preset, in file order.
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string attribute(const std::string& key) const;  // "" when absent
};
ExrFilm readExr(const std::string& path);

struct PngOptions {
  double exposureScale = 1.0;
  ToneCurve curve = ToneCurve::AcesFitted;
  std::span<const float> image;  // RGB to show instead of the beauty (e.g. the denoised image)
};

void writePng(const std::string& path, const FilmBuffers& film, const PngOptions& options);
// An 8-bit RGB image, rows from the top, written atomically as PNG (the editor's screenshots).
void writePngBytes(const std::string& path, int width, int height, const uint8_t* rgb);

// A display-referred 8-bit RGB image (a tone-mapped film, a contact sheet), row-major from the
// top-left pixel.
struct DisplayImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // 3 bytes per pixel
};
// What writePng writes for `film`: exposure, the tone curve, the sRGB encoding, 8 bits.
DisplayImage toneMapped(const FilmBuffers& film, const PngOptions& options);
void writePng(const std::string& path, const DisplayImage& image);

inline constexpr const char* kPresetAttribute = "glow:preset";

}  // namespace glow
