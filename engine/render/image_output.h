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
  // Denoised RGB (3 floats per pixel). When not empty it is the Combined pass and the raw beauty
  // becomes Noisy Image, as in Cycles.
  std::span<const float> denoised;
  ExrWindow window;  // a tile of a larger frame (glow render --region)
  // Whether the header says when the file was written (OpenEXR's capDate). A wedge's points
  // leave it empty, so the same point gives the same bytes on every run and every shard.
  bool stampDate = true;
  // 16-bit half floats for the colour passes (Combined, Noisy Image, Denoising Albedo, Emit,
  // Surface Albedo); depth, normals, variances and sample counts stay 32-bit float.
  bool halfColour = false;
};

// One multilayer OpenEXR, every channel in the view layer `ViewLayer` as Cycles names its passes
// (docs/renderer.md "EXR layers"): ViewLayer.Combined.RGBA [, ViewLayer.Noisy Image.RGBA],
// then MODEL.md section 4's buffers Depth.Z, Normal.XYZ, Denoising Albedo.RGB, Variance.X, the
// light-path split Emit.RGB, Emit Variance.X, Scattered Variance.X, Surface Albedo.RGB,
// Surface Normal.XYZ, Surface Depth.Z, and Sample Count.X. ZIP-compressed, Rec.709 chromaticities,
// the software name, and a miss's depth kMissDepth (finite: compositing filters turn inf into NaN).
// `path` follows io/atomic_file.h's output rules and ends in .exr.
void writeExr(const std::string& path, const FilmBuffers& film, const ExrOptions& options);

// An EXR written by writeExr, read back: the film's buffers in the file's units (the exposure
// stays applied; the raw beauty, from Noisy Image when the file was denoised; a miss's depth
// +inf again) and the preset it stores. Also reads the flat channel names glow wrote before
// issue 14 (R G B, depth.Z, ...). Throws GlowError naming the file and a missing channel.
struct ExrFilm {
  FilmBuffers film;
  std::string presetJson;
  std::vector<float> denoised;  // Combined when the file was denoised (it has Noisy Image), else empty
  ExrWindow window;             // fullWidth/fullHeight are the frame's (the film's own when whole)
  // The file's "glow:..." string attributes other than the preset, by name (OpenEXR keeps them sorted).
  std::vector<std::pair<std::string, std::string>> attributes;
  std::string attribute(const std::string& key) const;  // "" when absent
};
ExrFilm readExr(const std::string& path);

// The quick-look PNG: exposure, then an OpenColorIO display/view of the active config
// (render/colour_config.h; the built-in config's defaults are sRGB and "ACES 1.0 - SDR Video").
struct PngOptions {
  double exposureScale = 1.0;
  std::string display;  // empty: the config's default display
  std::string view;     // empty: the display's default view
  std::span<const float> image;  // RGB to show instead of the beauty (e.g. the denoised image)
};

// `path` follows io/atomic_file.h's output rules and ends in .png.
void writePng(const std::string& path, const FilmBuffers& film, const PngOptions& options);
// An 8-bit RGB image, rows from the top, written atomically as PNG (the editor's screenshots).
void writePngBytes(const std::string& path, int width, int height, const uint8_t* rgb);

// A display-referred 8-bit RGB image (a tone-mapped film, a contact sheet), row-major from the
// top-left pixel.
struct DisplayImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // 3 bytes per pixel
  std::string display = {};        // the OpenColorIO display it is encoded for ("" when unknown)
};
// What writePng writes for `film`: exposure, then the OpenColorIO display/view, 8 bits.
DisplayImage toneMapped(const FilmBuffers& film, const PngOptions& options);
void writePng(const std::string& path, const DisplayImage& image);

inline constexpr const char* kPresetAttribute = "glow:preset";
inline constexpr const char* kExrLayer = "ViewLayer";
// The depth written where the camera ray hits nothing: Cycles' 1e10, large and finite.
inline constexpr double kMissDepth = 1e10;
inline constexpr const char* kMissDepthAttribute = "glow:miss_depth";

}  // namespace glow
