#include "render/image_output.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <Imath/half.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>

#include "core/build_info.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "render/colour_config.h"

namespace glow {

namespace {

// Writes `pixels` (interleaved, spec.nchannels per pixel, in spec.format) to a temporary file
// with the plugin `format`, then renames it to `path` (io/atomic_file.h: what may be replaced,
// stale temporaries, signals), which must end in `extension` (outputFormat). `pixelType` is the
// pixels' type in memory (UNKNOWN: each channel in its spec.channelformats type). The temporary
// file's name does not end in the format's extension, so the plugin is chosen by name rather
// than inferred.
void writeAtomically(const std::string& path, const char* format, const char* extension, const OIIO::ImageSpec& spec,
                     OIIO::TypeDesc pixelType, const void* pixels) {
  outputFormat(path, {extension});
  TemporaryFile temp(path);
  auto fail = [&](const std::string& why) { failPath(path, "cannot write: " + why); };
  auto out = OIIO::ImageOutput::create(format);
  if (!out) fail(std::string("no ") + format + " writer: " + OIIO::geterror());
  // Encoded into memory, then written by TemporaryFile::write: OpenImageIO's PNG writer does
  // not report a failed write (a full disk gave a cut PNG and exit code 0).
  OIIO::Filesystem::IOVecOutput encoded;
  if (!out->set_ioproxy(&encoded)) fail(std::string("the ") + format + " writer cannot write to memory");
  if (!out->open(temp.path(), spec)) fail(out->geterror());
  const bool wrote = out->write_image(pixelType, pixels);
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

// How the film's float buffers map to EXR channels: the one table the writer and the reader
// share (docs/renderer.md "EXR layers"). Every channel is `ViewLayer.<Pass>.<channel>`, the way
// Cycles names its multilayer passes, so Blender's compositor reads each as a pass of the view
// layer and Nuke as the layer ViewLayer_<Pass>. `exposurePower` says how the camera's exposure
// applies (radiance once, variance squared, features not at all); `colour` passes become half
// floats with --half; `legacy` are the names glow wrote before issue 14, still read.
struct ExrPass {
  std::vector<float> FilmBuffers::*buffer;
  const char* pass;
  std::vector<std::string> channels;  // one per value of a pixel
  int exposurePower;
  bool colour;
  std::vector<std::string> legacy;
  bool isDepth = false;
};

const std::vector<ExrPass>& featurePasses() {
  static const std::vector<ExrPass> passes = {
      {&FilmBuffers::depth, "Depth", {"Z"}, 0, false, {"depth.Z"}, true},
      {&FilmBuffers::normal, "Normal", {"X", "Y", "Z"}, 0, false, {"normal.X", "normal.Y", "normal.Z"}},
      {&FilmBuffers::albedo, "Denoising Albedo", {"R", "G", "B"}, 0, true, {"albedo.R", "albedo.G", "albedo.B"}},
      {&FilmBuffers::variance, "Variance", {"X"}, 2, false, {"variance"}},
      {&FilmBuffers::emission, "Emit", {"R", "G", "B"}, 1, true, {"emission.R", "emission.G", "emission.B"}},
      {&FilmBuffers::emissionVariance, "Emit Variance", {"X"}, 2, false, {"emission.variance"}},
      {&FilmBuffers::scatteredVariance, "Scattered Variance", {"X"}, 2, false, {"scattered.variance"}},
      {&FilmBuffers::surfaceAlbedo, "Surface Albedo", {"R", "G", "B"}, 0, true,
       {"surface.albedo.R", "surface.albedo.G", "surface.albedo.B"}},
      {&FilmBuffers::surfaceNormal, "Surface Normal", {"X", "Y", "Z"}, 0, false,
       {"surface.normal.X", "surface.normal.Y", "surface.normal.Z"}},
      {&FilmBuffers::surfaceDepth, "Surface Depth", {"Z"}, 0, false, {"surface.depth.Z"}, true},
  };
  return passes;
}

std::string channelName(const char* pass, const std::string& channel) {
  return std::string(kExrLayer) + "." + pass + "." + channel;
}

double exposureFactor(double scale, int power) { return power == 0 ? 1.0 : (power == 1 ? scale : scale * scale); }

void requireBufferSize(size_t actual, size_t expected, const std::string& what) {
  if (actual != expected)
    throw GlowError("writeExr: film buffer '" + what + "' has " + std::to_string(actual) + " values, expected " +
                    std::to_string(expected));
}

// One pixel's channels in the file's per-channel formats (OIIO's "native" layout).
class NativePixels {
 public:
  NativePixels(size_t pixels, const std::vector<OIIO::TypeDesc>& formats) : formats_(formats) {
    for (const OIIO::TypeDesc& f : formats) stride_ += f.size();
    bytes_.resize(pixels * stride_);
  }
  // Sets channel `c` of pixel `i`; a value beyond the channel's range saturates, NaN becomes 0.
  void set(size_t i, size_t c, double value) {
    unsigned char* at = &bytes_[i * stride_ + offset(c)];
    if (!std::isfinite(value)) value = std::isnan(value) ? 0.0 : std::copysign(1e300, value);
    if (formats_[c] == OIIO::TypeDesc::HALF) {
      const Imath::half h(static_cast<float>(std::clamp(value, -65504.0, 65504.0)));
      std::memcpy(at, &h, sizeof h);
    } else {
      const float f = static_cast<float>(std::clamp(value, double(-FLT_MAX), double(FLT_MAX)));
      std::memcpy(at, &f, sizeof f);
    }
  }
  const void* data() const { return bytes_.data(); }

 private:
  size_t offset(size_t c) {
    if (offsets_.empty()) {
      size_t o = 0;
      for (const OIIO::TypeDesc& f : formats_) {
        offsets_.push_back(o);
        o += f.size();
      }
    }
    return offsets_[c];
  }
  std::vector<OIIO::TypeDesc> formats_;
  std::vector<size_t> offsets_;
  size_t stride_ = 0;
  std::vector<unsigned char> bytes_;
};

}  // namespace

void writeExr(const std::string& path, const FilmBuffers& film, const ExrOptions& options) {
  requireSize(options.denoised, film, "writeExr: denoised image");
  const size_t n = pixelCount(film);
  requireBufferSize(film.beauty.size(), 3 * n, "R G B");
  requireBufferSize(film.sampleCount.size(), n, "samplecount");
  for (const ExrPass& p : featurePasses()) requireBufferSize((film.*p.buffer).size(), p.channels.size() * n, p.pass);
  const bool denoised = !options.denoised.empty();
  const OIIO::TypeDesc colour = options.halfColour ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;

  // Combined is the final image (denoised when there is one) and Noisy Image the raw beauty, as
  // in Cycles; both RGBA.
  std::vector<std::string> names;
  std::vector<OIIO::TypeDesc> formats;
  auto addPass = [&](const char* pass, const std::vector<std::string>& channels, OIIO::TypeDesc format) {
    for (const std::string& c : channels) {
      names.push_back(channelName(pass, c));
      formats.push_back(format);
    }
  };
  addPass("Combined", {"R", "G", "B", "A"}, colour);
  if (denoised) addPass("Noisy Image", {"R", "G", "B", "A"}, colour);
  int depthChannel = -1;
  for (const ExrPass& p : featurePasses()) {
    if (p.isDepth && depthChannel < 0) depthChannel = static_cast<int>(names.size());
    addPass(p.pass, p.channels, p.colour ? colour : OIIO::TypeDesc::FLOAT);
  }
  addPass("Sample Count", {"X"}, OIIO::TypeDesc::FLOAT);
  const int nc = static_cast<int>(names.size());

  OIIO::ImageSpec spec(film.width, film.height, nc, colour);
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
  spec.channelformats = formats;
  spec.alpha_channel = 3;
  spec.z_channel = depthChannel;
  spec.attribute("compression", "zip");
  if (!options.stampDate) spec.attribute("DateTime", "");  // OpenImageIO stamps the time otherwise
  // Linear Rec.709 / sRGB primaries with a D65 white: what every colour pass holds.
  static const float kRec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
  spec.attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8), kRec709);
  spec.attribute("Software", softwareName());
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute(kMissDepthAttribute, static_cast<float>(kMissDepth));
  spec.attribute(kPresetAttribute, options.presetJson);
  for (const auto& [key, value] : options.attributes) spec.attribute(key, value);

  const double s = options.exposureScale;
  const std::span<const float> combined = denoised ? options.denoised : std::span<const float>(film.beauty);
  NativePixels pixels(n, formats);
  for (size_t i = 0; i < n; ++i) {
    size_t c = 0;
    for (int k = 0; k < 3; ++k) pixels.set(i, c++, combined[3 * i + k] * s);
    pixels.set(i, c++, 1.0);
    if (denoised) {
      for (int k = 0; k < 3; ++k) pixels.set(i, c++, film.beauty[3 * i + k] * s);
      pixels.set(i, c++, 1.0);
    }
    for (const ExrPass& p : featurePasses()) {
      const size_t stride = p.channels.size();
      const double factor = exposureFactor(s, p.exposurePower);
      for (size_t k = 0; k < stride; ++k) {
        const double v = (film.*p.buffer)[stride * i + k];
        pixels.set(i, c++, p.isDepth && !(v < kMissDepth) ? kMissDepth : v * factor);
      }
    }
    pixels.set(i, c++, film.sampleCount[i]);
  }
  writeAtomically(path, "openexr", ".exr", spec, OIIO::TypeDesc::UNKNOWN, pixels.data());
}

ExrFilm readExr(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw GlowError("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  const size_t n = static_cast<size_t>(spec.width) * spec.height, nc = static_cast<size_t>(spec.nchannels);
  std::vector<float> data(n * nc);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()))
    throw GlowError("cannot read the pixels of " + path + ": " + in->geterror());
  // OpenEXR stores channels sorted by name: find each by its name (or the name before issue 14).
  auto find = [&](const std::string& name) -> std::optional<size_t> {
    for (size_t c = 0; c < nc; ++c)
      if (spec.channelnames[c] == name) return c;
    return std::nullopt;
  };
  auto channel = [&](const std::string& name, const std::string& legacy) {
    if (auto c = find(name)) return *c;
    if (auto c = find(legacy)) return *c;
    throw GlowError(path + " has no channel '" + name + "' (not written by this version of glow render?)");
  };
  auto read = [&](const char* pass, const std::vector<std::string>& channels, const std::vector<std::string>& legacy,
                  std::vector<float>& out) {
    out.resize(n * channels.size());
    for (size_t k = 0; k < channels.size(); ++k) {
      const size_t c = channel(channelName(pass, channels[k]), legacy[k]);
      for (size_t i = 0; i < n; ++i) out[channels.size() * i + k] = data[i * nc + c];
    }
  };
  ExrFilm out;
  out.film.width = spec.width;
  out.film.height = spec.height;
  // The raw beauty: Noisy Image when the file was denoised, else Combined.
  const bool denoised = find(channelName("Noisy Image", "R")).has_value();
  read(denoised ? "Noisy Image" : "Combined", {"R", "G", "B"}, {"R", "G", "B"}, out.film.beauty);
  for (const ExrPass& p : featurePasses()) {
    std::vector<float>& buffer = out.film.*p.buffer;
    read(p.pass, p.channels, p.legacy, buffer);
    if (p.isDepth)  // the file's finite stand-in for a miss is +inf in memory again
      for (float& z : buffer)
        if (z >= static_cast<float>(kMissDepth)) z = std::numeric_limits<float>::infinity();
  }
  std::vector<float> count;
  read("Sample Count", {"X"}, {"samplecount"}, count);
  out.film.sampleCount.resize(n);
  for (size_t i = 0; i < n; ++i) {
    if (!(count[i] >= 0.0f && count[i] <= 4294967295.0f && count[i] == std::floor(count[i])))
      throw GlowError(path + ": samplecount of pixel (" + std::to_string(i % spec.width) + ", " +
                      std::to_string(i / spec.width) + ") is " + std::to_string(count[i]) +
                      ", not a whole number of samples");
    out.film.sampleCount[i] = static_cast<uint32_t>(count[i]);
  }
  // A denoised file's Combined is the denoised image.
  if (denoised) read("Combined", {"R", "G", "B"}, {"denoised.R", "denoised.G", "denoised.B"}, out.denoised);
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
  const DisplayTransform display = ColourConfig::active()->displayTransform(options.display, options.view);
  const std::span<const float> rgb = options.image.empty() ? std::span<const float>(film.beauty) : options.image;
  return {film.width, film.height, display.encode(rgb, options.exposureScale), display.display()};
}

void writePng(const std::string& path, const FilmBuffers& film, const PngOptions& options) {
  writePng(path, toneMapped(film, options));
}

void writePng(const std::string& path, const DisplayImage& image) {
  if (image.width < 1 || image.height < 1 || image.rgb.size() != 3 * static_cast<size_t>(image.width) * image.height)
    throw GlowError("cannot write " + path + ": the image is " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + " with " + std::to_string(image.rgb.size()) + " bytes");
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  // Display-referred, for viewers that read it.
  if (!image.display.empty()) spec.attribute("oiio:ColorSpace", image.display);
  spec.attribute("Software", softwareName());
  writeAtomically(path, "png", ".png", spec, spec.format, image.rgb.data());
}

void writePngBytes(const std::string& path, int width, int height, const uint8_t* rgb) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("Software", softwareName());
  writeAtomically(path, "png", ".png", spec, spec.format, rgb);
}

}  // namespace glow
