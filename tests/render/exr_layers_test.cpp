// Issue 14's EXR conventions, checked with OpenEXR's own API (not OpenImageIO, which wrote the
// file): every channel lies in a layer (Imf::ChannelList::layers), in the view layer
// "ViewLayer" as Cycles names its passes, so Blender's multilayer reader splits each name into
// view layer / pass / channel and Nuke into layer / channel; half floats for the colour passes
// with halfColour only; a miss's depth the finite kMissDepth; Rec.709 chromaticities and the
// software name in the header.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "core/build_info.h"
#include "render/image_output.h"
#include "support/test_paths.h"

namespace glow {
namespace {

// A film whose every buffer holds a value that tells where it came from; pixel 0 sees nothing.
FilmBuffers labelledFilm(int w, int h) {
  FilmBuffers f;
  f.width = w;
  f.height = h;
  const size_t n = static_cast<size_t>(w) * h;
  auto fill = [&](FilmPlane<float>& b, size_t stride, float base) {
    b.resize(n * stride);
    for (size_t i = 0; i < b.size(); ++i) b[i] = base + 0.001f * static_cast<float>(i);
  };
  fill(f.beauty, 3, 1.0f);
  fill(f.albedo, 3, 0.25f);
  fill(f.normal, 3, -0.5f);
  fill(f.depth, 1, 3.0f);
  fill(f.variance, 1, 1e-6f);  // small: half floats would flush it
  fill(f.emission, 3, 0.5f);
  fill(f.emissionVariance, 1, 2e-6f);
  fill(f.scatteredVariance, 1, 3e-6f);
  fill(f.surfaceAlbedo, 3, 0.125f);
  fill(f.surfaceNormal, 3, 0.5f);
  fill(f.surfaceDepth, 1, 4.0f);
  f.sampleCount.assign(n, 4097);  // not exact in half
  f.depth[0] = f.surfaceDepth[0] = std::numeric_limits<float>::infinity();
  return f;
}

// Blender's multilayer reader (imb_exr_split_channel_name): the last token is the channel, the
// one before it the pass, the rest the view layer. Nuke's layer is everything before the last dot.
struct SplitName {
  std::string viewLayer, pass, channel;
};
SplitName split(const std::string& name) {
  const size_t last = name.rfind('.');
  const size_t second = last == std::string::npos || last == 0 ? std::string::npos : name.rfind('.', last - 1);
  if (last == std::string::npos || second == std::string::npos) return {"", "", name};
  return {name.substr(0, second), name.substr(second + 1, last - second - 1), name.substr(last + 1)};
}

TEST(ExrLayers, EveryChannelIsAPassOfTheViewLayer) {
  test::TempDir dir;
  const FilmBuffers film = labelledFilm(5, 3);
  const std::vector<float> denoised(film.beauty.size(), 0.75f);
  ExrOptions options;
  options.denoised = denoised;
  options.halfColour = true;
  writeExr(dir.file("layers.exr"), film, options);

  Imf::InputFile file(dir.file("layers.exr").c_str());
  const Imf::ChannelList& channels = file.header().channels();
  std::set<std::string> layers;
  channels.layers(layers);
  int total = 0;
  for (auto it = channels.begin(); it != channels.end(); ++it, ++total) {
    const std::string name = it.name();
    const SplitName s = split(name);
    EXPECT_EQ(s.viewLayer, "ViewLayer") << name;
    EXPECT_FALSE(s.pass.empty()) << name;
    // One letter: Blender reads any single-letter channel id, and Nuke maps R G B A to rgba.
    EXPECT_EQ(s.channel.size(), 1u) << name;
    EXPECT_EQ(layers.count("ViewLayer." + s.pass), 1u) << name << " is outside OpenEXR's layers";
  }
  // What OpenEXR's layer API sees, layer by layer (channels come back sorted by name).
  std::map<std::string, std::string> expected = {
      {"Combined", "ABGR"}, {"Noisy Image", "ABGR"}, {"Depth", "Z"}, {"Normal", "XYZ"},
      {"Denoising Albedo", "BGR"}, {"Variance", "X"}, {"Emit", "BGR"}, {"Emit Variance", "X"},
      {"Scattered Variance", "X"}, {"Surface Albedo", "BGR"}, {"Surface Normal", "XYZ"}, {"Surface Depth", "Z"},
      {"Sample Count", "X"}};
  EXPECT_EQ(layers.size(), expected.size());
  for (const auto& [pass, letters] : expected) {
    Imf::ChannelList::ConstIterator first, last;
    channels.channelsInLayer("ViewLayer." + pass, first, last);
    std::string got;
    for (auto it = first; it != last; ++it) got += split(it.name()).channel;
    std::sort(got.begin(), got.end());
    std::string want = letters;
    std::sort(want.begin(), want.end());
    EXPECT_EQ(got, want) << pass;
  }
  EXPECT_EQ(total, 29);

  // Half floats for colour only: depth, normals, variances and sample counts keep float.
  const std::set<std::string> colour = {"Combined", "Noisy Image", "Denoising Albedo", "Emit", "Surface Albedo"};
  for (auto it = channels.begin(); it != channels.end(); ++it)
    EXPECT_EQ(it.channel().type, colour.count(split(it.name()).pass) ? Imf::HALF : Imf::FLOAT) << it.name();

  // Header: Rec.709 primaries with D65 white, the software, the miss depth.
  ASSERT_TRUE(Imf::hasChromaticities(file.header()));
  const Imf::Chromaticities c = Imf::chromaticities(file.header());
  EXPECT_FLOAT_EQ(c.red.x, 0.64f);
  EXPECT_FLOAT_EQ(c.green.y, 0.60f);
  EXPECT_FLOAT_EQ(c.blue.x, 0.15f);
  EXPECT_FLOAT_EQ(c.white.x, 0.3127f);
  EXPECT_FLOAT_EQ(c.white.y, 0.3290f);
  const auto* software = file.header().findTypedAttribute<Imf::StringAttribute>("Software");
  ASSERT_NE(software, nullptr) << "no Software string attribute";
  EXPECT_EQ(software->value(), softwareName());

  // Pixels through OpenEXR: the miss is kMissDepth (finite), Combined is the denoised image and
  // Noisy Image the raw beauty, and float channels keep what half would lose.
  const Imath::Box2i dw = file.header().dataWindow();
  const int w = dw.max.x - dw.min.x + 1, h = dw.max.y - dw.min.y + 1;
  std::vector<float> depth(w * h), combined(w * h), noisy(w * h), variance(w * h), count(w * h);
  Imf::FrameBuffer fb;
  auto slice = [&](const char* name, std::vector<float>& out) {
    fb.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(out.data()), sizeof(float), sizeof(float) * w));
  };
  slice("ViewLayer.Depth.Z", depth);
  slice("ViewLayer.Combined.R", combined);
  slice("ViewLayer.Noisy Image.R", noisy);
  slice("ViewLayer.Variance.X", variance);
  slice("ViewLayer.Sample Count.X", count);
  file.setFrameBuffer(fb);
  file.readPixels(dw.min.y, dw.max.y);
  EXPECT_EQ(depth[0], static_cast<float>(kMissDepth));
  EXPECT_TRUE(std::isfinite(depth[0]));
  EXPECT_EQ(depth[1], film.depth[1]);
  for (int i = 0; i < w * h; ++i) {
    EXPECT_EQ(combined[i], 0.75f);  // exact in half
    EXPECT_NEAR(noisy[i], film.beauty[3 * i], 1e-3 * film.beauty[3 * i]);  // half: 11 bits
    EXPECT_EQ(variance[i], film.variance[i]);
    EXPECT_EQ(count[i], 4097.0f);
  }
}

TEST(ExrLayers, FullFloatUnlessAskedAndReadBackAsTheFilm) {
  test::TempDir dir;
  const FilmBuffers film = labelledFilm(4, 2);
  writeExr(dir.file("float.exr"), film, {});
  {
    Imf::InputFile file(dir.file("float.exr").c_str());
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
      EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
    // Without a denoised image there is no Noisy Image: Combined is the beauty.
    EXPECT_EQ(file.header().channels().findChannel("ViewLayer.Noisy Image.R"), nullptr);
  }
  const ExrFilm back = readExr(dir.file("float.exr"));
  EXPECT_EQ(back.film.beauty, film.beauty);
  EXPECT_TRUE(std::isinf(back.film.depth[0])) << "a miss reads back as +inf";
  EXPECT_EQ(back.film.depth[1], film.depth[1]);
  EXPECT_EQ(back.film.sampleCount, film.sampleCount);
}

// The references in tests/data were written before issue 14 with flat names (R G B, depth.Z,
// samplecount, ...); readExr still reads them.
TEST(ExrLayers, ReadsTheFlatNamesOfEarlierFiles) {
  const ExrFilm old = readExr(std::string(GLOW_TEST_DATA_DIR) + "/default_scene_160x90_4096spp_seed1001.exr");
  EXPECT_EQ(old.film.width, 160);
  EXPECT_EQ(old.film.beauty.size(), 160u * 90u * 3u);
  EXPECT_EQ(old.film.sampleCount.front(), 4096u);
}

}  // namespace
}  // namespace glow
