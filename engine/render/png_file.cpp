#include "render/png_file.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <string>
#include <cstring>

#include "core/error.h"
#include "core/memory_budget.h"
#include "io/file_access.h"

namespace glow {

namespace {

// libpng reports an error by calling this and expects it not to return: the message is kept and
// the jump goes back to the setjmp of the function that called libpng, which throws.
void onError(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void onWarning(png_structp, png_const_charp) {}

void appendBytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::vector<char>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + size);
}
void flushNothing(png_structp) {}

// The encoder's libpng calls, between a setjmp and the jump an error makes: no C++ object is
// created here, so none is skipped. Returns false on an error.
bool encodeInto(png_structp png, png_infop info, int width, int height, const uint8_t* rgb, png_textp text,
                bool srgb, std::vector<char>* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, out, appendBytes, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // sRGB with the gAMA and cHRM chunks that say the same, for readers that know only those.
  if (srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_set_text(png, info, text, 1);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, rgb + 3 * static_cast<size_t>(width) * y);
  png_write_end(png, info);
  return true;
}

struct PngHeader {
  png_uint_32 width = 0, height = 0;
  int bitDepth = 0, colourType = 0;
  bool srgb = false;
  double gamma = 0.0;
};

// Walks the file's chunks before libpng does: a chunk that claims more bytes than the file holds
// after it is damage, and libpng would first allocate and clear a buffer of the claimed size (up
// to 2 GB: tests/fuzz/regressions/image/oom-png-chunk took 11 s under ASan). Empty when the
// chunks fit (or the file is not a PNG, which libpng says); else what is wrong, and where.
std::string chunkLengthError(std::FILE* file) {
  png_byte signature[8];
  const bool png = std::fread(signature, 1, 8, file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
  std::fseek(file, 0, SEEK_SET);
  if (!png) return {};  // libpng says what is wrong with it
  std::fseek(file, 0, SEEK_END);
  const long size = std::ftell(file);
  std::fseek(file, 8, SEEK_SET);  // the signature
  std::string problem;
  for (long at = 8; size >= 0 && at + 8 <= size;) {
    unsigned char head[8];
    if (std::fread(head, 1, 8, file) != 8) break;
    const uint64_t length = (uint64_t{head[0]} << 24) | (uint64_t{head[1]} << 16) | (uint64_t{head[2]} << 8) | head[3];
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    const uint64_t after = static_cast<uint64_t>(size - at - 8);
    if (length + 4 > after) {  // its data and CRC
      problem = "a damaged PNG: the chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) +
                " bytes, and the file has " + std::to_string(after) + " after its header";
      break;
    }
    if (type == "IEND") break;
    at += 8 + static_cast<long>(length) + 4;
    std::fseek(file, at, SEEK_SET);
  }
  std::fseek(file, 0, SEEK_SET);
  return problem;
}

// The decoder's libpng calls in two parts around the allocation of the pixels (which happens in
// C++, outside any setjmp): the header, then the rows. Each returns false on an error.
bool readHeader(png_structp png, png_infop info, std::FILE* file, PngHeader* header) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  // 65536 pixels a side; no ancillary chunk (text, ICC profile) above 8 MB once decompressed and
  // at most 1000 of them: a damaged file must not make libpng allocate gigabytes (fuzz_image).
  png_set_user_limits(png, 1u << 16, 1u << 16);
  png_set_chunk_malloc_max(png, 8u << 20);
  png_set_chunk_cache_max(png, 1000);
  png_read_info(png, info);
  header->width = png_get_image_width(png, info);
  header->height = png_get_image_height(png, info);
  header->bitDepth = png_get_bit_depth(png, info);
  header->colourType = png_get_color_type(png, info);
  header->srgb = png_get_valid(png, info, PNG_INFO_sRGB) != 0;
  double gamma = 0.0;
  if (png_get_valid(png, info, PNG_INFO_gAMA) && png_get_gAMA(png, info, &gamma) && gamma > 0.0)
    header->gamma = 1.0 / gamma;  // the chunk stores the decoding exponent's inverse
  // Every file to 8- or 16-bit RGB: palette and low-bit grey expanded, grey repeated, alpha dropped.
  png_set_expand(png);
  png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  if (header->bitDepth == 16) png_set_swap(png);  // to the machine's little-endian uint16_t
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return png_get_rowbytes(png, info) == header->width * 3 * (header->bitDepth == 16 ? 2 : 1);
}

bool readRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

}  // namespace

std::vector<char> encodePng(int width, int height, const uint8_t* rgb, const PngEncoding& encoding) {
  if (width < 1 || height < 1) throw GlowError("PNG: a " + std::to_string(width) + "x" + std::to_string(height) + " image");
  std::string error;
  std::vector<char> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw GlowError("PNG: libpng cannot start an encoder");
  }
  std::string key = "Software", value = encoding.software;
  png_text text{};
  text.compression = PNG_TEXT_COMPRESSION_NONE;
  text.key = key.data();
  text.text = value.data();
  text.text_length = value.size();
  const bool ok = encodeInto(png, info, width, height, rgb, &text, encoding.srgb, &out);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw GlowError("PNG: " + error);
  return out;
}

DecodedPng decodePng(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) failPath(path, std::string("cannot open: ") + std::strerror(errno));
  std::string error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  auto fail = [&](const std::string& why) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    std::fclose(file);
    failPath(path, why);
  };
  if (!info) fail("libpng cannot start a decoder");
  if (const std::string damage = chunkLengthError(file); !damage.empty()) fail(damage);
  PngHeader header;
  if (!readHeader(png, info, file, &header)) fail("not a PNG glow can read (" + (error.empty() ? "unsupported layout" : error) + ")");
  const size_t w = header.width, h = header.height, sampleBytes = header.bitDepth == 16 ? 2 : 1;
  // The decoded bytes and the float pixels, before either exists.
  try {
    requireMemory(bytesFor(static_cast<uint64_t>(w) * h, 3 * (sampleBytes + 4)),
                  "the " + std::to_string(w) + "x" + std::to_string(h) + " image " + displayPath(path));
  } catch (const GlowError& e) {
    fail(e.what());
  }
  std::vector<unsigned char> bytes(w * h * 3 * sampleBytes);
  std::vector<png_bytep> rows(h);
  for (size_t y = 0; y < h; ++y) rows[y] = bytes.data() + y * w * 3 * sampleBytes;
  if (!readRows(png, info, rows.data())) fail("a damaged PNG (" + error + ")");
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);

  DecodedPng out;
  out.width = static_cast<int>(w);
  out.height = static_cast<int>(h);
  out.bitDepth = header.bitDepth;
  out.srgbChunk = header.srgb;
  out.fileGamma = header.gamma;
  out.rgb.resize(w * h * 3);
  for (size_t i = 0; i < out.rgb.size(); ++i) {
    if (sampleBytes == 2) {
      uint16_t v;
      std::memcpy(&v, &bytes[2 * i], 2);
      out.rgb[i] = static_cast<float>(v) / 65535.0f;
    } else {
      out.rgb[i] = static_cast<float>(bytes[i]) / 255.0f;
    }
  }
  return out;
}

}  // namespace glow
