#include "render/image_input.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/memory_budget.h"
#include "io/file_access.h"
#include "render/png_file.h"

namespace glow {

namespace {

constexpr int kMaxSide = 1 << 16;

void requireImageMemory(int64_t width, int64_t height, uint64_t bytesPerPixel, const std::string& path) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    failPath(path, "a " + std::to_string(width) + "x" + std::to_string(height) + " image (1 to " +
                       std::to_string(kMaxSide) + " pixels a side)");
  requireMemory(bytesFor(static_cast<uint64_t>(width) * static_cast<uint64_t>(height), bytesPerPixel),
                "the " + std::to_string(width) + "x" + std::to_string(height) + " image " + displayPath(path));
}

// The RGB channels of an EXR: R, G, B; else the first layer that has all three (L.R, L.G, L.B,
// as a render's Combined pass); else luminance Y; else the first channel, as grey.
std::array<std::string, 3> rgbChannels(const Imf::ChannelList& channels, const std::string& path) {
  if (channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B")) return {"R", "G", "B"};
  for (auto it = channels.begin(); it != channels.end(); ++it) {
    const std::string name = it.name();
    if (name.size() < 2 || name.compare(name.size() - 2, 2, ".R") != 0) continue;
    const std::string layer = name.substr(0, name.size() - 1);
    if (channels.findChannel(layer + "G") && channels.findChannel(layer + "B")) return {name, layer + "G", layer + "B"};
  }
  if (channels.findChannel("Y")) return {"Y", "Y", "Y"};
  if (channels.begin() == channels.end()) failPath(path, "an EXR without channels");
  const std::string first = channels.begin().name();
  return {first, first, first};
}

InputImage readExrImage(const std::string& path) {
  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  const Imath::Box2i data = header.dataWindow();
  // The pixels, their working-space copy and the radiance, before any of them exists.
  requireImageMemory(int64_t(data.max.x) - data.min.x + 1, int64_t(data.max.y) - data.min.y + 1, 3 * 4 * 3, path);
  InputImage out;
  out.width = data.max.x - data.min.x + 1;
  out.height = data.max.y - data.min.y + 1;
  out.rgb.assign(static_cast<size_t>(out.width) * out.height * 3, 0.0f);
  const std::array<std::string, 3> names = rgbChannels(header.channels(), path);
  Imf::FrameBuffer frame;
  const bool grey = names[1] == names[0];
  for (int k = 0; k < (grey ? 1 : 3); ++k)
    frame.insert(names[k], Imf::Slice::Make(Imf::FLOAT, out.rgb.data() + k, data, 3 * sizeof(float)));
  file.setFrameBuffer(frame);
  file.readPixels(data.min.y, data.max.y);
  if (grey)
    for (size_t i = 0; i < out.rgb.size(); i += 3) out.rgb[i + 1] = out.rgb[i + 2] = out.rgb[i];
  const Imf::PixelType type = header.channels().findChannel(names[0])->type;
  out.floatingPoint = type != Imf::UINT;
  return out;
}

// Radiance RGBE (Greg Ward's format, as Blender, Houdini and HDRI sites write it): a text header
// ending in an empty line, "-Y <height> +X <width>", then rows, flat or run-length encoded.
class RgbeReader {
 public:
  explicit RgbeReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) failPath(path, std::string("cannot open: ") + std::strerror(errno));
  }

  InputImage read() {
    readHeader();
    InputImage out;
    out.width = width_;
    out.height = height_;
    requireImageMemory(width_, height_, 4 + 3 * 4 * 3, path_);
    out.rgb.resize(static_cast<size_t>(width_) * height_ * 3);
    std::vector<unsigned char> row(4 * static_cast<size_t>(width_));
    for (int y = 0; y < height_; ++y) {
      readRow(row, y);
      for (int x = 0; x < width_; ++x) {
        const unsigned char* p = &row[4 * static_cast<size_t>(x)];
        // (mantissa) * 2^(exponent - 128 - 8), as Ward's rgbe.c; exponent 0 is black.
        const float scale = p[3] == 0 ? 0.0f : std::ldexp(1.0f, p[3] - 136);
        for (int k = 0; k < 3; ++k) out.rgb[3 * (static_cast<size_t>(y) * width_ + x) + k] = p[k] * scale;
      }
    }
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { failPath(path_, "Radiance HDR: " + why); }

  // One header line, read a byte at a time so a file without line breaks is not read whole.
  std::string line() {
    std::string text;
    for (int c; (c = in_.get()) != '\n';) {
      if (c == EOF || text.size() >= 4096) fail("the header ends early or has a line over 4096 bytes");
      text.push_back(static_cast<char>(c));
    }
    return text;
  }

  void readHeader() {
    if (line().rfind("#?", 0) != 0) fail("no #?RADIANCE signature");
    for (std::string text; !(text = line()).empty();) {
      if (text.rfind("FORMAT=", 0) == 0 && text != "FORMAT=32-bit_rle_rgbe")
        fail("the pixels are " + text.substr(7) + "; glow reads 32-bit_rle_rgbe");
    }
    std::istringstream resolution(line());
    std::string yAxis, xAxis;
    int64_t h = 0, w = 0;
    if (!(resolution >> yAxis >> h >> xAxis >> w) || yAxis != "-Y" || xAxis != "+X")
      fail("the resolution line is not \"-Y <height> +X <width>\" (other orientations are not read)");
    requireImageMemory(w, h, 4 + 3 * 4 * 3, path_);
    width_ = static_cast<int>(w);
    height_ = static_cast<int>(h);
  }

  unsigned char byte() {
    const int c = in_.get();
    if (c == EOF) fail("the pixels end early");
    return static_cast<unsigned char>(c);
  }

  // One row of RGBE quadruples: the adaptive run-length encoding (a 2 2 w_hi w_lo marker, then
  // each component's runs in turn) for widths 8..32767, else flat quadruples with Ward's old
  // runs (1 1 1 n: repeat the previous pixel n << shift times).
  void readRow(std::vector<unsigned char>& row, int y) {
    unsigned char first[4];
    for (unsigned char& c : first) c = byte();
    if (width_ >= 8 && width_ < 32768 && first[0] == 2 && first[1] == 2 && !(first[2] & 0x80)) {
      if ((first[2] << 8 | first[3]) != width_) fail("row " + std::to_string(y) + " has the wrong length");
      for (int k = 0; k < 4; ++k)
        for (int x = 0; x < width_;) {
          int count = byte();
          const bool run = count > 128;
          if (run) count -= 128;
          if (count == 0 || x + count > width_) fail("row " + std::to_string(y) + " runs past its end");
          const unsigned char value = run ? byte() : 0;
          for (int i = 0; i < count; ++i, ++x) row[4 * static_cast<size_t>(x) + k] = run ? value : byte();
        }
      return;
    }
    int shift = 0;
    for (int x = 0; x < width_;) {
      unsigned char p[4];
      if (x == 0) std::memcpy(p, first, 4);
      else
        for (unsigned char& c : p) c = byte();
      if (p[0] == 1 && p[1] == 1 && p[2] == 1) {
        if (x == 0) fail("row " + std::to_string(y) + " repeats a pixel before its first");
        const int64_t count = static_cast<int64_t>(p[3]) << shift;
        if (x + count > width_) fail("row " + std::to_string(y) + " runs past its end");
        for (int64_t i = 0; i < count; ++i, ++x) std::memcpy(&row[4 * static_cast<size_t>(x)], &row[4 * static_cast<size_t>(x - 1)], 4);
        shift += 8;
        if (shift > 24) fail("row " + std::to_string(y) + " has an overlong run");
        continue;
      }
      std::memcpy(&row[4 * static_cast<size_t>(x)], p, 4);
      shift = 0;
      ++x;
    }
  }

  std::string path_;
  std::ifstream in_;
  int width_ = 0, height_ = 0;
};

InputImage readPngImage(const std::string& path) {
  DecodedPng png = decodePng(path);
  InputImage out;
  out.width = png.width;
  out.height = png.height;
  out.rgb = std::move(png.rgb);
  out.floatingPoint = false;
  // OpenImageIO's reading of the chunks: sRGB, or a gAMA of 1 for linear; else nothing said.
  if (png.srgbChunk) out.colourSpace = "sRGB";
  else if (png.fileGamma > 0.0 && std::abs(png.fileGamma - 1.0) < 0.01) out.colourSpace = "Linear";
  return out;
}

std::string leadingBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) failPath(path, std::string("cannot open: ") + std::strerror(errno));
  std::string bytes(8, '\0');
  in.read(bytes.data(), 8);
  bytes.resize(static_cast<size_t>(in.gcount()));
  return bytes;
}

}  // namespace

InputImage readImageFile(const std::string& path) {
  const std::string magic = leadingBytes(path);
  try {
    if (magic.rfind("\x76\x2f\x31\x01", 0) == 0) return readExrImage(path);
    if (magic.rfind("#?", 0) == 0) return RgbeReader(path).read();
    if (magic.rfind("\x89PNG", 0) == 0) return readPngImage(path);
  } catch (const GlowError&) {
    throw;
  } catch (const std::exception& e) {  // OpenEXR's Iex exceptions
    failPath(path, std::string("cannot read: ") + e.what());
  }
  failPath(path, "not an OpenEXR, Radiance HDR or PNG file (the formats glow reads; convert it to .exr or .hdr)");
}

}  // namespace glow
