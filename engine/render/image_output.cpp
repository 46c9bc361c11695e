#include "render/image_output.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include "core/build_info.h"
#include "core/error.h"
#include "core/local_time.h"
#include "core/memory_budget.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "render/colour_config.h"
#include "render/png_file.h"

namespace glow {

namespace {

// An OpenEXR file encoded into memory, then written by TemporaryFile::write, which checks every
// write and honours SIGINT/SIGTERM between chunks (io/atomic_file.h).
class EncodedExr : public Imf::OStream {
 public:
  EncodedExr() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (at_ + n > bytes_.size()) bytes_.resize(at_ + n);
    std::memcpy(bytes_.data() + at_, c, n);
    at_ += n;
  }
  uint64_t tellp() override { return at_; }
  void seekp(uint64_t at) override { at_ = at; }
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
  uint64_t at_ = 0;
};

// Writes `bytes` to a temporary file beside `path` and renames it over `path` (io/atomic_file.h:
// what may be replaced, stale temporaries, signals). The caller has checked the extension
// (outputFormat) before encoding.
void writeAtomically(const std::string& path, const std::vector<char>& bytes) {
  TemporaryFile temp(path);
  temp.write(bytes.data(), bytes.size());
  temp.commit();
}

// OpenEXR's compressor threads (ZIP compresses 16 scanlines a block, blocks in parallel).
int exrThreads() {
  static const int threads = [] {
    const int n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    Imf::setGlobalThreadCount(n);
    return n;
  }();
  return threads;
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
  FilmPlane<float> FilmBuffers::*buffer;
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

// One file channel's values, planar, as OpenEXR reads them from a float slice. What a pixel
// cannot hold is made finite first: NaN becomes 0, a value beyond the channel's range saturates
// (OpenEXR would turn a float above 65504 into a half infinity).
struct ExrChannel {
  std::string name;
  Imf::PixelType type;
  std::vector<float> values;
  std::vector<Imath::half> halves;  // values as the file stores a HALF channel (OpenEXR's writer does not convert)
  void set(size_t i, double value) {
    if (!std::isfinite(value)) value = std::isnan(value) ? 0.0 : std::copysign(1e300, value);
    const double limit = type == Imf::HALF ? 65504.0 : double(FLT_MAX);
    values[i] = static_cast<float>(std::clamp(value, -limit, limit));
  }
  Imf::Slice slice(const Imath::Box2i& window) {
    if (type == Imf::FLOAT) return Imf::Slice::Make(Imf::FLOAT, values.data(), window);
    halves.assign(values.begin(), values.end());
    return Imf::Slice::Make(Imf::HALF, halves.data(), window);
  }
};

}  // namespace

void writeExr(const std::string& path, const FilmBuffers& film, const ExrOptions& options) {
  outputFormat(path, {".exr"});
  requireSize(options.denoised, film, "writeExr: denoised image");
  const size_t n = pixelCount(film);
  requireBufferSize(film.beauty.size(), 3 * n, "R G B");
  requireBufferSize(film.sampleCount.size(), n, "samplecount");
  for (const ExrPass& p : featurePasses()) requireBufferSize((film.*p.buffer).size(), p.channels.size() * n, p.pass);
  const bool denoised = !options.denoised.empty();
  const Imf::PixelType colour = options.halfColour ? Imf::HALF : Imf::FLOAT;
  const ExrWindow& w = options.window;
  if (w.fullWidth > 0 && (w.x < 0 || w.y < 0 || w.x + film.width > w.fullWidth || w.y + film.height > w.fullHeight))
    throw GlowError("writeExr: a " + std::to_string(film.width) + "x" + std::to_string(film.height) + " tile at (" +
                    std::to_string(w.x) + ", " + std::to_string(w.y) + ") does not fit a " +
                    std::to_string(w.fullWidth) + "x" + std::to_string(w.fullHeight) + " frame");

  // Combined is the final image (denoised when there is one) and Noisy Image the raw beauty, as
  // in Cycles; both RGBA.
  std::vector<ExrChannel> channels;
  auto addPass = [&](const char* pass, const std::vector<std::string>& names, Imf::PixelType type) {
    for (const std::string& c : names) channels.push_back({channelName(pass, c), type, std::vector<float>(n), {}});
  };
  addPass("Combined", {"R", "G", "B", "A"}, colour);
  if (denoised) addPass("Noisy Image", {"R", "G", "B", "A"}, colour);
  for (const ExrPass& p : featurePasses()) addPass(p.pass, p.channels, p.colour ? colour : Imf::FLOAT);
  addPass("Sample Count", {"X"}, Imf::FLOAT);

  const double s = options.exposureScale;
  const std::span<const float> combined = denoised ? options.denoised : std::span<const float>(film.beauty);
  for (size_t i = 0; i < n; ++i) {
    size_t c = 0;
    for (int k = 0; k < 3; ++k) channels[c++].set(i, combined[3 * i + k] * s);
    channels[c++].set(i, 1.0);
    if (denoised) {
      for (int k = 0; k < 3; ++k) channels[c++].set(i, film.beauty[3 * i + k] * s);
      channels[c++].set(i, 1.0);
    }
    for (const ExrPass& p : featurePasses()) {
      const size_t stride = p.channels.size();
      const double factor = exposureFactor(s, p.exposurePower);
      for (size_t k = 0; k < stride; ++k) {
        const double v = (film.*p.buffer)[stride * i + k];
        channels[c++].set(i, p.isDepth && !(v < kMissDepth) ? kMissDepth : v * factor);
      }
    }
    channels[c++].set(i, film.sampleCount[i]);
  }

  // The frame is the display window from (0, 0); a tile's pixels are its data window in it.
  const int fullWidth = w.fullWidth > 0 ? w.fullWidth : film.width, fullHeight = w.fullWidth > 0 ? w.fullHeight : film.height;
  const Imath::Box2i display({0, 0}, {fullWidth - 1, fullHeight - 1});
  const Imath::Box2i data({w.x, w.y}, {w.x + film.width - 1, w.y + film.height - 1});
  Imf::Header header(display, data, 1.0f, Imath::V2f(0, 0), 1.0f, Imf::INCREASING_Y, Imf::ZIP_COMPRESSION);
  // Linear Rec.709 / sRGB primaries with a D65 white: what every colour pass holds.
  Imf::addChromaticities(header, Imf::Chromaticities({0.64f, 0.33f}, {0.30f, 0.60f}, {0.15f, 0.06f}, {0.3127f, 0.3290f}));
  header.insert("Software", Imf::StringAttribute(softwareName()));
  if (options.stampDate) Imf::addCapDate(header, localTimeText("%Y:%m:%d %H:%M:%S"));  // OpenEXR's capDate format
  header.insert(kMissDepthAttribute, Imf::FloatAttribute(static_cast<float>(kMissDepth)));
  header.insert(kPresetAttribute, Imf::StringAttribute(options.presetJson));
  for (const auto& [key, value] : options.attributes) header.insert(key, Imf::StringAttribute(value));
  Imf::FrameBuffer frame;
  for (ExrChannel& c : channels) {
    header.channels().insert(c.name, Imf::Channel(c.type));
    frame.insert(c.name, c.slice(data));
  }
  EncodedExr encoded;
  try {
    Imf::OutputFile file(encoded, header, exrThreads());
    file.setFrameBuffer(frame);
    file.writePixels(film.height);
  } catch (const std::exception& e) {
    failPath(path, std::string("cannot write: ") + e.what());
  }
  writeAtomically(path, encoded.bytes());
}

ExrFilm readExr(const std::string& path) {
  // Through the checked place for user paths first: a FIFO would block the reader for ever.
  if (pathKind(path) != PathKind::RegularFile) failPath(path, "cannot read: not a regular file (" + describeKind(path) + ")");
  try {
    Imf::InputFile file(path.c_str(), exrThreads());
    const Imf::Header& header = file.header();
    const Imath::Box2i data = header.dataWindow(), display = header.displayWindow();
    const int64_t wide = int64_t(data.max.x) - data.min.x + 1, high = int64_t(data.max.y) - data.min.y + 1;
    if (wide < 1 || high < 1 || wide > (1 << 20) || high > (1 << 20))
      throw GlowError(path + ": a " + std::to_string(wide) + "x" + std::to_string(high) + " data window");
    const int width = static_cast<int>(wide), height = static_cast<int>(high);
    const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
    // The film glow keeps in memory (about 30 floats a pixel), before any of it exists.
    requireMemory(bytesFor(n, 4 * 40), "the " + std::to_string(width) + "x" + std::to_string(height) + " image " + displayPath(path));
    auto has = [&](const std::string& name) { return header.channels().findChannel(name) != nullptr; };
    auto channel = [&](const std::string& name, const std::string& legacy) {
      if (has(name)) return name;
      if (has(legacy)) return legacy;
      throw GlowError(path + " has no channel '" + name + "' (not written by this version of glow render?)");
    };
    // Each buffer is read interleaved straight from the file: channel k of a pass with `stride`
    // values a pixel lands at out[stride * i + k].
    Imf::FrameBuffer frame;
    auto read = [&](const char* pass, const std::vector<std::string>& channels, const std::vector<std::string>& legacy,
                    auto& out) {  // a FilmPlane or a plain vector of floats
      const size_t stride = channels.size();
      out.assign(n * stride, 0.0f);
      for (size_t k = 0; k < stride; ++k)
        frame.insert(channel(channelName(pass, channels[k]), legacy[k]),
                     Imf::Slice::Make(Imf::FLOAT, out.data() + k, data, sizeof(float) * stride));
    };
    ExrFilm out;
    out.film.width = width;
    out.film.height = height;
    // The raw beauty: Noisy Image when the file was denoised, else Combined.
    const bool denoised = has(channelName("Noisy Image", "R"));
    read(denoised ? "Noisy Image" : "Combined", {"R", "G", "B"}, {"R", "G", "B"}, out.film.beauty);
    for (const ExrPass& p : featurePasses()) read(p.pass, p.channels, p.legacy, out.film.*p.buffer);
    std::vector<float> count;
    read("Sample Count", {"X"}, {"samplecount"}, count);
    // A denoised file's Combined is the denoised image.
    if (denoised) read("Combined", {"R", "G", "B"}, {"denoised.R", "denoised.G", "denoised.B"}, out.denoised);
    file.setFrameBuffer(frame);
    file.readPixels(data.min.y, data.max.y);

    for (const ExrPass& p : featurePasses())
      if (p.isDepth)  // the file's finite stand-in for a miss is +inf in memory again
        for (float& z : out.film.*p.buffer)
          if (z >= static_cast<float>(kMissDepth)) z = std::numeric_limits<float>::infinity();
    out.film.sampleCount.resize(n);
    for (size_t i = 0; i < n; ++i) {
      if (!(count[i] >= 0.0f && count[i] <= 4294967295.0f && count[i] == std::floor(count[i])))
        throw GlowError(path + ": samplecount of pixel (" + std::to_string(i % width) + ", " + std::to_string(i / width) +
                        ") is " + std::to_string(count[i]) + ", not a whole number of samples");
      out.film.sampleCount[i] = static_cast<uint32_t>(count[i]);
    }
    out.window = {data.min.x - display.min.x, data.min.y - display.min.y, display.max.x - display.min.x + 1,
                  display.max.y - display.min.y + 1};
    for (auto it = header.begin(); it != header.end(); ++it) {
      const auto* text = dynamic_cast<const Imf::StringAttribute*>(&it.attribute());
      if (!text) continue;
      const std::string name = it.name();
      if (name == kPresetAttribute) out.presetJson = text->value();
      else if (name.rfind("glow:", 0) == 0) out.attributes.emplace_back(name, text->value());
    }
    return out;
  } catch (const GlowError&) {
    throw;
  } catch (const std::exception& e) {
    throw GlowError("cannot read " + path + ": " + e.what());
  }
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
  // Display-referred: the sRGB chunk when the display is sRGB, for viewers that read it.
  const bool srgb = image.display == "sRGB" || image.display == "srgb";
  outputFormat(path, {".png"});
  writeAtomically(path, encodePng(image.width, image.height, image.rgb.data(), {softwareName(), srgb}));
}

void writePngBytes(const std::string& path, int width, int height, const uint8_t* rgb) {
  outputFormat(path, {".png"});
  writeAtomically(path, encodePng(width, height, rgb, {softwareName(), false}));
}

}  // namespace glow
