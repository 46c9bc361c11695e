#include "render/image_output.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"

namespace glow {

namespace {

// Writes `pixels` (interleaved, spec.nchannels per pixel, in spec.format) to a temporary file
// with the plugin `format`, then renames it to `path`. The temporary file's name does not end in
// the format's extension, so the plugin is chosen by name rather than inferred.
void writeAtomically(const std::string& path, const char* format, const OIIO::ImageSpec& spec, const void* pixels) {
  const std::string temp = temporaryPathFor(path);
  auto fail = [&](const std::string& why) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw GlowError("cannot write " + path + ": " + why);
  };
  auto out = OIIO::ImageOutput::create(format);
  if (!out) fail(std::string("no ") + format + " writer: " + OIIO::geterror());
  if (!out->open(temp, spec)) fail(out->geterror());
  const bool wrote = out->write_image(spec.format, pixels);
  const std::string writeError = wrote ? std::string() : out->geterror();
  const bool closed = out->close();
  if (!wrote) fail(writeError.empty() ? "write failed (disk full?)" : writeError);
  if (!closed) fail(out->geterror().empty() ? "close failed (disk full?)" : out->geterror());
  out.reset();
  commitTemporaryFile(temp, path);
}

size_t pixelCount(const FilmBuffers& f) { return static_cast<size_t>(f.width) * f.height; }

void requireSize(std::span<const float> image, const FilmBuffers& film, const char* what) {
  if (!image.empty() && image.size() != 3 * pixelCount(film))
    throw GlowError(std::string(what) + ": expected " + std::to_string(3 * pixelCount(film)) + " floats, got " +
                    std::to_string(image.size()));
}

}  // namespace

void writeExr(const std::string& path, const FilmBuffers& film, const ExrOptions& options) {
  requireSize(options.denoised, film, "writeExr: denoised image");
  std::vector<std::string> names = {"R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B",
                                    "normal.X", "normal.Y", "normal.Z", "depth.Z", "variance", "samplecount"};
  const bool denoised = !options.denoised.empty();
  if (denoised) names.insert(names.end(), {"denoised.R", "denoised.G", "denoised.B"});
  const int nc = static_cast<int>(names.size());

  OIIO::ImageSpec spec(film.width, film.height, nc, OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.alpha_channel = 3;
  spec.z_channel = 10;
  spec.attribute("compression", "zip");
  spec.attribute(kPresetAttribute, options.presetJson);
  for (const auto& [key, value] : options.attributes) spec.attribute(key, value);

  const double s = options.exposureScale;
  const size_t n = pixelCount(film);
  std::vector<float> pixels(n * nc);
  for (size_t i = 0; i < n; ++i) {
    float* p = &pixels[i * nc];
    for (int c = 0; c < 3; ++c) {
      p[c] = static_cast<float>(film.beauty[3 * i + c] * s);
      p[4 + c] = film.albedo[3 * i + c];
      p[7 + c] = film.normal[3 * i + c];
      if (denoised) p[13 + c] = static_cast<float>(options.denoised[3 * i + c] * s);
    }
    p[3] = 1.0f;
    p[10] = film.depth[i];
    p[11] = static_cast<float>(film.variance[i] * s * s);
    p[12] = static_cast<float>(film.sampleCount[i]);
  }
  writeAtomically(path, "openexr", spec, pixels.data());
}

void writePng(const std::string& path, const FilmBuffers& film, const PngOptions& options) {
  requireSize(options.image, film, "writePng: image");
  const std::span<const float> rgb = options.image.empty() ? std::span<const float>(film.beauty) : options.image;
  const size_t n = pixelCount(film);
  std::vector<unsigned char> pixels(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const Rgb radiance = Rgb(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) * options.exposureScale;
    const Rgb display = toneMap(isFinite(radiance) ? radiance : Rgb(0.0), options.curve);
    for (int c = 0; c < 3; ++c) pixels[3 * i + c] = static_cast<unsigned char>(std::lround(display[c] * 255.0));
  }
  OIIO::ImageSpec spec(film.width, film.height, 3, OIIO::TypeDesc::UINT8);
  writeAtomically(path, "png", spec, pixels.data());
}

}  // namespace glow
