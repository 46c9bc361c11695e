// The scene image readers (render/image_input.h) against files an independent library wrote:
// OpenImageIO's Radiance writer (run-length rows at a width of 8 or more, flat ones below), an
// OpenEXR of luminance only and a layered one, 16-bit grey PNG with a linear gAMA; what is not
// one of the three formats, or is cut short, is refused naming the file.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <fstream>

#include "core/error.h"
#include "core/rng.h"
#include "render/image_input.h"
#include "support/test_paths.h"

namespace glow {
namespace {

void writeWithOiio(const std::string& path, int w, int h, int channels, OIIO::TypeDesc type, const void* pixels,
                   const std::vector<std::string>& names = {}, const char* colourSpace = nullptr) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << path;
  OIIO::ImageSpec spec(w, h, channels, type);
  if (!names.empty()) spec.channelnames = names;
  if (colourSpace) spec.attribute("oiio:ColorSpace", colourSpace);
  ASSERT_TRUE(out->open(path, spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(type, pixels)) << out->geterror();
  ASSERT_TRUE(out->close());
}

std::string errorOf(const std::string& path) {
  try {
    readImageFile(path);
  } catch (const GlowError& e) {
    return e.what();
  }
  return "no error";
}

// RGBE keeps 8 mantissa bits against the largest component: each value within 1/128 of the
// pixel's largest (the shared exponent's quantum, truncated by the writer).
TEST(ImageInput, RadianceFilesReadBackToTheirSharedExponentsPrecision) {
  test::TempDir dir;
  for (int width : {64, 5}) {  // run-length rows, and rows too short for them
    SCOPED_TRACE(width);
    const int height = 3;
    Pcg32 rng(17 + width);
    std::vector<float> pixels(static_cast<size_t>(width) * height * 3);
    for (float& v : pixels) v = static_cast<float>(std::exp(std::log(1e-3) + rng.nextDouble() * std::log(1e6)));
    for (int k = 0; k < 3; ++k) pixels[3 * 7 % pixels.size() + k] = 0.0f;  // a black pixel
    const std::string path = dir.file("sky" + std::to_string(width) + ".hdr");
    writeWithOiio(path, width, height, 3, OIIO::TypeDesc::FLOAT, pixels.data());
    const InputImage image = readImageFile(path);
    ASSERT_EQ(image.width, width);
    ASSERT_EQ(image.height, height);
    EXPECT_TRUE(image.floatingPoint);
    for (size_t p = 0; p < pixels.size() / 3; ++p) {
      const float largest = std::max({pixels[3 * p], pixels[3 * p + 1], pixels[3 * p + 2]});
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(image.rgb[3 * p + k], pixels[3 * p + k], largest / 128.0f) << "pixel " << p << " channel " << k;
    }
  }
}

TEST(ImageInput, ExrOfLuminanceOrLayersGivesItsRgb) {
  test::TempDir dir;
  const std::vector<float> grey = {0.5f, 2.0f, 8.0f, 32.0f, 1e5f, 0.0f};
  writeWithOiio(dir.file("grey.exr"), 3, 2, 1, OIIO::TypeDesc::FLOAT, grey.data(), {"Y"});
  const InputImage g = readImageFile(dir.file("grey.exr"));
  ASSERT_EQ(g.rgb.size(), 18u);
  for (size_t i = 0; i < grey.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(g.rgb[3 * i + k], grey[i]);  // float: exact, above half's range too
  // A render's layered channels: the layer with R, G and B (OpenEXR sorts channels by name).
  const std::vector<float> layered = {1, 2, 3, 4, 5, 6};
  writeWithOiio(dir.file("layers.exr"), 1, 1, 6, OIIO::TypeDesc::FLOAT, layered.data(),
                {"ViewLayer.Combined.R", "ViewLayer.Combined.G", "ViewLayer.Combined.B", "ViewLayer.Depth.Z",
                 "ViewLayer.Emit.X", "ViewLayer.Emit.Y"});
  const InputImage l = readImageFile(dir.file("layers.exr"));
  EXPECT_EQ(l.rgb, (std::vector<float>{1, 2, 3}));
}

TEST(ImageInput, SixteenBitGreyPngIsScaledToOneAndALinearGammaIsSaid) {
  test::TempDir dir;
  const std::vector<uint16_t> codes = {0, 1000, 32768, 65535};
  writeWithOiio(dir.file("grey.png"), 2, 2, 1, OIIO::TypeDesc::UINT16, codes.data(), {}, "Linear");
  const InputImage image = readImageFile(dir.file("grey.png"));
  ASSERT_EQ(image.rgb.size(), 12u);
  EXPECT_FALSE(image.floatingPoint);
  EXPECT_EQ(image.colourSpace, "Linear");
  for (size_t i = 0; i < codes.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(image.rgb[3 * i + k], codes[i] / 65535.0f);
}

TEST(ImageInput, OtherFormatsAndCutFilesAreRefusedNamingTheFile) {
  test::TempDir dir;
  const std::vector<unsigned char> rgb(16 * 16 * 3, 100);
  writeWithOiio(dir.file("sky.jpg"), 16, 16, 3, OIIO::TypeDesc::UINT8, rgb.data());
  EXPECT_NE(errorOf(dir.file("sky.jpg")).find("sky.jpg: not an OpenEXR, Radiance HDR or PNG file"), std::string::npos)
      << errorOf(dir.file("sky.jpg"));
  std::vector<float> pixels(64 * 4 * 3, 1.5f);
  for (const char* name : {"cut.hdr", "cut.exr", "cut.png"}) {
    SCOPED_TRACE(name);
    const std::string whole = dir.file(std::string("whole") + (name + 3));
    if (std::string(name) == "cut.png") writeWithOiio(whole, 64, 4, 3, OIIO::TypeDesc::UINT8, rgb.data());
    else writeWithOiio(whole, 64, 4, 3, OIIO::TypeDesc::FLOAT, pixels.data());
    std::ifstream in(whole, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir.file(name), std::ios::binary) << bytes.substr(0, bytes.size() * 2 / 3);
    EXPECT_NE(errorOf(dir.file(name)).find(name), std::string::npos) << errorOf(dir.file(name));
  }
  std::ofstream(dir.file("tall.hdr")) << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000000 +X 100000000\n";
  EXPECT_NE(errorOf(dir.file("tall.hdr")).find("1 to 65536 pixels a side"), std::string::npos) << errorOf(dir.file("tall.hdr"));
  // A chunk that claims more than the file holds (the fuzzer's regression: libpng would clear
  // a buffer of the claimed 1.9 GB first) is refused before libpng reads it.
  const std::string damaged = std::string(GLOW_TEST_DATA_DIR) + "/../fuzz/regressions/image/oom-png-chunk";
  EXPECT_NE(errorOf(damaged).find("the chunk at byte 152 claims 1862271075 bytes"), std::string::npos) << errorOf(damaged);
  std::ofstream(dir.file("xyz.hdr")) << "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 1 +X 1\n";
  EXPECT_NE(errorOf(dir.file("xyz.hdr")).find("32-bit_rle_xyze"), std::string::npos) << errorOf(dir.file("xyz.hdr"));
}

}  // namespace
}  // namespace glow
