#include "render/image_output.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_access.h"

namespace glow {

namespace {

// Writes `pixels` (interleaved, spec.nchannels per pixel, in spec.format) to a temporary file
// with the plugin `format`, then renames it to `path` (io/atomic_file.h: what may be replaced,
// stale temporaries, signals). The temporary file's name does not end in the format's extension,
// so the plugin is chosen by name rather than inferred.
void writeAtomically(const std::string& path, const char* format, const OIIO::ImageSpec& spec, const void* pixels) {
  TemporaryFile temp(path);
  auto fail = [&](const std::string& why) { failPath(path, "cannot write: " + why); };
  auto out = OIIO::ImageOutput::create(format);
  if (!out) fail(std::string("no ") + format + " writer: " + OIIO::geterror());
  // Encoded into memory, then written by TemporaryFile::write: OpenImageIO's PNG writer does
  // not report a failed write (a full disk gave a cut PNG and exit code 0).
  OIIO::Filesystem::IOVecOutput encoded;
  if (!out->set_ioproxy(&encoded)) fail(std::string("the ") + format + " writer cannot write to memory");
  if (!out->open(temp.path(), spec)) fail(out->geterror());
  const bool wrote = out->write_image(spec.format, pixels);
  const std::string writeError = wrote ? std::string() : out->geterror();
  const bool closed = out->close();
  if (!wrote) fail(writeError.empty() ? "write failed" : writeError);
  if (!closed) fail(out->geterror().empty() ? "close failed" : out->geterror());
  out.reset();
  temp.write(encoded.buffer().data(), encoded.buffer().size());
  temp.commit();
}

size_t pixelCount(const FilmBuffers& f) { return static_cast<size_t>(f.width) * f.height; }

void requireSize(std::span<const float> image, const FilmBuffers& film, const char* what) {
  if (!image.empty() && image.size() != 3 * pixelCount(film))
    throw GlowError(std::string(what) + ": expected " + std::to_string(3 * pixelCount(film)) + " floats, got " +
                    std::to_string(image.size()));
}

// How the film's float buffers map to EXR channels, in file order after R G B A: the one table
// the writer and the reader share. `exposurePower` says how the camera's exposure scale applies
// (radiance once, variance squared, features not at all).
struct ChannelGroup {
  std::vector<float> FilmBuffers::*buffer;
  std::vector<std::string> names;  // one per value of a pixel
  int exposurePower;
};

const std::vector<ChannelGroup>& featureChannels() {
  static const std::vector<ChannelGroup> groups = {
      {&FilmBuffers::albedo, {"albedo.R", "albedo.G", "albedo.B"}, 0},
      {&FilmBuffers::normal, {"normal.X", "normal.Y", "normal.Z"}, 0},
      {&FilmBuffers::depth, {"depth.Z"}, 0},
      {&FilmBuffers::variance, {"variance"}, 2},
      {&FilmBuffers::emission, {"emission.R", "emission.G", "emission.B"}, 1},
      {&FilmBuffers::emissionVariance, {"emission.variance"}, 2},
      {&FilmBuffers::scatteredVariance, {"scattered.variance"}, 2},
      {&FilmBuffers::surfaceAlbedo, {"surface.albedo.R", "surface.albedo.G", "surface.albedo.B"}, 0},
      {&FilmBuffers::surfaceNormal, {"surface.normal.X", "surface.normal.Y", "surface.normal.Z"}, 0},
      {&FilmBuffers::surfaceDepth, {"surface.depth.Z"}, 0},
  };
  return groups;
}

double exposureFactor(double scale, int power) { return power == 0 ? 1.0 : (power == 1 ? scale : scale * scale); }

}  // namespace

namespace {
void requireBufferSize(size_t actual, size_t expected, const std::string& what) {
  if (actual != expected)
    throw GlowError("writeExr: film buffer '" + what + "' has " + std::to_string(actual) + " values, expected " +
                    std::to_string(expected));
}
}  // namespace

void writeExr(const std::string& path, const FilmBuffers& film, const ExrOptions& options) {
  requireSize(options.denoised, film, "writeExr: denoised image");
  const size_t n = pixelCount(film);
  requireBufferSize(film.beauty.size(), 3 * n, "R G B");
  requireBufferSize(film.sampleCount.size(), n, "samplecount");
  std::vector<std::string> names = {"R", "G", "B", "A"};
  int depthChannel = -1;
  for (const ChannelGroup& g : featureChannels()) {
    requireBufferSize((film.*g.buffer).size(), g.names.size() * n, g.names.front());
    if (g.buffer == &FilmBuffers::depth) depthChannel = static_cast<int>(names.size());
    names.insert(names.end(), g.names.begin(), g.names.end());
  }
  names.push_back("samplecount");
  const bool denoised = !options.denoised.empty();
  if (denoised) names.insert(names.end(), {"denoised.R", "denoised.G", "denoised.B"});
  const int nc = static_cast<int>(names.size());

  OIIO::ImageSpec spec(film.width, film.height, nc, OIIO::TypeDesc::FLOAT);
  if (options.window.fullWidth > 0) {
    const ExrWindow& w = options.window;
    if (w.x < 0 || w.y < 0 || w.x + film.width > w.fullWidth || w.y + film.height > w.fullHeight)
      throw GlowError("writeExr: a " + std::to_string(film.width) + "x" + std::to_string(film.height) +
                      " tile at (" + std::to_string(w.x) + ", " + std::to_string(w.y) + ") does not fit a " +
                      std::to_string(w.fullWidth) + "x" + std::to_string(w.fullHeight) + " frame");
    spec.x = w.x;
    spec.y = w.y;
    spec.full_x = spec.full_y = 0;
    spec.full_width = w.fullWidth;
    spec.full_height = w.fullHeight;
  }
  spec.channelnames = names;
  spec.alpha_channel = 3;
  spec.z_channel = depthChannel;
  spec.attribute("compression", "zip");
  if (!options.stampDate) spec.attribute("DateTime", "");  // OpenImageIO stamps the time otherwise
  spec.attribute(kPresetAttribute, options.presetJson);
  for (const auto& [key, value] : options.attributes) spec.attribute(key, value);

  const double s = options.exposureScale;
  std::vector<float> pixels(n * nc);
  for (size_t i = 0; i < n; ++i) {
    float* p = &pixels[i * nc];
    for (int c = 0; c < 3; ++c) *p++ = static_cast<float>(film.beauty[3 * i + c] * s);
    *p++ = 1.0f;
    for (const ChannelGroup& g : featureChannels()) {
      const size_t stride = g.names.size();
      const double factor = exposureFactor(s, g.exposurePower);
      for (size_t c = 0; c < stride; ++c) *p++ = static_cast<float>((film.*g.buffer)[stride * i + c] * factor);
    }
    *p++ = static_cast<float>(film.sampleCount[i]);
    if (denoised)
      for (int c = 0; c < 3; ++c) *p++ = static_cast<float>(options.denoised[3 * i + c] * s);
  }
  writeAtomically(path, "openexr", spec, pixels.data());
}

ExrFilm readExr(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw GlowError("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  const size_t n = static_cast<size_t>(spec.width) * spec.height, nc = static_cast<size_t>(spec.nchannels);
  std::vector<float> data(n * nc);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
    throw GlowError("cannot read the pixels of " + path + ": " + in->geterror());
  // OpenEXR stores channels sorted by name: find each by its name.
  auto channel = [&](const std::string& name) {
    for (size_t c = 0; c < nc; ++c)
      if (spec.channelnames[c] == name) return c;
    throw GlowError(path + " has no channel '" + name + "' (not written by this version of glow render?)");
  };
  auto read = [&](const std::vector<std::string>& names, std::vector<float>& out) {
    out.resize(n * names.size());
    for (size_t k = 0; k < names.size(); ++k) {
      const size_t c = channel(names[k]);
      for (size_t i = 0; i < n; ++i) out[names.size() * i + k] = data[i * nc + c];
    }
  };
  ExrFilm out;
  out.film.width = spec.width;
  out.film.height = spec.height;
  read({"R", "G", "B"}, out.film.beauty);
  for (const ChannelGroup& g : featureChannels()) read(g.names, out.film.*g.buffer);
  std::vector<float> count;
  read({"samplecount"}, count);
  out.film.sampleCount.resize(n);
  for (size_t i = 0; i < n; ++i) {
    if (!(count[i] >= 0.0f && count[i] <= 4294967295.0f && count[i] == std::floor(count[i])))
      throw GlowError(path + ": samplecount of pixel (" + std::to_string(i % spec.width) + ", " +
                      std::to_string(i / spec.width) + ") is " + std::to_string(count[i]) +
                      ", not a whole number of samples");
    out.film.sampleCount[i] = static_cast<uint32_t>(count[i]);
  }
  bool hasDenoised = false;
  for (const std::string& name : spec.channelnames) hasDenoised |= name == "denoised.R";
  if (hasDenoised) read({"denoised.R", "denoised.G", "denoised.B"}, out.denoised);
  out.window = {spec.x, spec.y, spec.full_width, spec.full_height};
  out.presetJson = spec.get_string_attribute(kPresetAttribute);
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    const std::string name = p.name().string();
    if (name.rfind("glow:", 0) == 0 && name != kPresetAttribute && p.type() == OIIO::TypeDesc::STRING)
      out.attributes.emplace_back(name, p.get_string());
  }
  return out;
}

std::string ExrFilm::attribute(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return v;
  return "";
}

DisplayImage toneMapped(const FilmBuffers& film, const PngOptions& options) {
  requireSize(options.image, film, "writePng: image");
  const std::span<const float> rgb = options.image.empty() ? std::span<const float>(film.beauty) : options.image;
  const size_t n = pixelCount(film);
  DisplayImage out{film.width, film.height, std::vector<unsigned char>(3 * n)};
  for (size_t i = 0; i < n; ++i) {
    const Rgb radiance = Rgb(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]) * options.exposureScale;
    const Rgb display = toneMap(isFinite(radiance) ? radiance : Rgb(0.0), options.curve);
    for (int c = 0; c < 3; ++c) out.rgb[3 * i + c] = static_cast<unsigned char>(std::lround(display[c] * 255.0));
  }
  return out;
}

void writePng(const std::string& path, const FilmBuffers& film, const PngOptions& options) {
  writePng(path, toneMapped(film, options));
}

void writePng(const std::string& path, const DisplayImage& image) {
  if (image.width < 1 || image.height < 1 || image.rgb.size() != 3 * static_cast<size_t>(image.width) * image.height)
    throw GlowError("cannot write " + path + ": the image is " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " with " + std::to_string(image.rgb.size()) + " bytes");
  writePngBytes(path, image.width, image.height, image.rgb.data());
}

void writePngBytes(const std::string& path, int width, int height, const uint8_t* rgb) {
  writeAtomically(path, "png", OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8), rgb);
}

}  // namespace glow
