// Writing films to disk (render/image_output.h) and `glow render` end to end: the EXR keeps
// every channel and the preset, the PNG is tone-mapped, and a failed write is a clear error that
// leaves no file under the final name (nor a temporary beside it).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/preset.h"
#include "render/image_output.h"
#include "render/oidn_denoiser.h"
#include "glow_scenes.h"
#include "render/renderer.h"
#include "render/srgb.h"
#include "test_scenes.h"

namespace glow {
namespace {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("glow_render_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Files in `dir` other than `keep` (temporaries would show up here).
std::vector<std::string> strayFiles(const fs::path& dir, const std::string& keep = "") {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != keep) out.push_back(e.path().filename().string());
  return out;
}

FilmBuffers smallFilm() {
  const Scene scene = testing::materialsScene(12, 8);
  return testing::render(scene, 4).resolve();
}

TEST(ExrOutput, RoundTripKeepsEveryChannelAndThePreset) {
  const fs::path dir = scratchDir("exr");
  const std::string path = (dir / "out.exr").string();
  const Scene scene = testing::materialsScene(12, 8);
  const FilmBuffers film = testing::render(scene, 4).resolve();
  std::vector<float> denoised(film.beauty.size());
  for (size_t i = 0; i < denoised.size(); ++i) denoised[i] = 0.5f * film.beauty[i] + 0.125f;
  ExrOptions options;
  options.exposureScale = 2.0;
  options.presetJson = presetToText(scene);
  options.attributes = {{"glow:spp", "4"}};
  options.denoised = denoised;
  writeExr(path, film, options);
  EXPECT_EQ(strayFiles(dir, "out.exr"), std::vector<std::string>{});

  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  ASSERT_EQ(spec.width, 12);
  ASSERT_EQ(spec.height, 8);
  ASSERT_EQ(spec.nchannels, 29);  // Combined and Noisy Image RGBA, 13 - 4 MODEL.md buffers, 12 of the light-path split
  std::vector<float> data(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()));
  // OpenEXR stores channels sorted by name; find each by name.
  auto channel = [&](const std::string& name) {
    for (int c = 0; c < spec.nchannels; ++c)
      if (spec.channelnames[c] == name) return c;
    ADD_FAILURE() << "missing channel " << name;
    return 0;
  };
  const int n = spec.width * spec.height;
  auto at = [&](const std::string& pass, const std::string& ch, int pixel) {
    return data[static_cast<size_t>(pixel) * spec.nchannels + channel("ViewLayer." + pass + "." + ch)];
  };
  const char* rgb[3] = {"R", "G", "B"};
  const char* xyz[3] = {"X", "Y", "Z"};
  auto depthOf = [](float v) { return std::isinf(v) ? float(kMissDepth) : v; };
  for (int p = 0; p < n; ++p) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_FLOAT_EQ(at("Noisy Image", rgb[c], p), 2.0f * film.beauty[3 * p + c]);
      EXPECT_FLOAT_EQ(at("Combined", rgb[c], p), 2.0f * denoised[3 * p + c]);
      EXPECT_FLOAT_EQ(at("Denoising Albedo", rgb[c], p), film.albedo[3 * p + c]);
      EXPECT_FLOAT_EQ(at("Normal", xyz[c], p), film.normal[3 * p + c]);
      EXPECT_FLOAT_EQ(at("Emit", rgb[c], p), 2.0f * film.emission[3 * p + c]);
      EXPECT_FLOAT_EQ(at("Surface Albedo", rgb[c], p), film.surfaceAlbedo[3 * p + c]);
      EXPECT_FLOAT_EQ(at("Surface Normal", xyz[c], p), film.surfaceNormal[3 * p + c]);
    }
    EXPECT_EQ(at("Surface Depth", "Z", p), depthOf(film.surfaceDepth[p]));
    EXPECT_FLOAT_EQ(at("Emit Variance", "X", p), 4.0f * film.emissionVariance[p]);
    EXPECT_FLOAT_EQ(at("Scattered Variance", "X", p), 4.0f * film.scatteredVariance[p]);
    EXPECT_FLOAT_EQ(at("Combined", "A", p), 1.0f);
    EXPECT_FLOAT_EQ(at("Noisy Image", "A", p), 1.0f);
    EXPECT_EQ(at("Depth", "Z", p), depthOf(film.depth[p]));
    EXPECT_FLOAT_EQ(at("Variance", "X", p), 4.0f * film.variance[p]);
    EXPECT_EQ(at("Sample Count", "X", p), 4.0f);
  }
  EXPECT_EQ(spec.get_string_attribute(kPresetAttribute), presetToText(scene));
  EXPECT_EQ(spec.get_string_attribute("glow:spp"), "4");
  // The stored preset is a preset: it parses back to the same scene settings.
  const Scene back = parsePreset(spec.get_string_attribute(kPresetAttribute), "exr", dir.string());
  EXPECT_EQ(back.render, scene.render);
  EXPECT_EQ(back.camera, scene.camera);
  in->close();
  fs::remove_all(dir);
}

// readExr gives back what writeExr wrote, every buffer of a film with glow in view (so the
// light-path split's buffers differ from the glow-aware ones), and names what a file lacks.
TEST(ExrOutput, ReadExrGivesBackEveryBufferOfTheFilm) {
  const fs::path dir = scratchDir("readexr");
  Scene scene = testing::materialsScene(16, 12);
  scene.discharge = testing::constantStrandSettings(0.05);
  scene.strands.push_back(ExplicitStrand{testing::straightCurve(Vec3(-1.5, 0.7, 0.8), Vec3(1.5, 0.7, 0.8))});
  const auto g = testing::buildGlowScene(scene);
  const Renderer renderer(g.render, rendererOptions(scene.render));
  Film film(16, 12);
  renderer.renderPass(film, 4);
  const FilmBuffers b = film.resolve();
  ExrOptions options;
  options.presetJson = presetToText(scene);
  writeExr((dir / "film.exr").string(), b, options);
  const ExrFilm back = readExr((dir / "film.exr").string());
  EXPECT_EQ(back.presetJson, options.presetJson);
  ASSERT_EQ(back.film.width, 16);
  ASSERT_EQ(back.film.height, 12);
  auto same = [](const FilmPlane<float>& x, const FilmPlane<float>& y, const char* what) {
    ASSERT_EQ(x.size(), y.size()) << what;
    for (size_t i = 0; i < x.size(); ++i)
      EXPECT_TRUE(x[i] == y[i] || (std::isinf(x[i]) && std::isinf(y[i]))) << what << " " << i;
  };
  same(back.film.beauty, b.beauty, "beauty");
  same(back.film.albedo, b.albedo, "albedo");
  same(back.film.normal, b.normal, "normal");
  same(back.film.depth, b.depth, "depth");
  same(back.film.variance, b.variance, "variance");
  same(back.film.emission, b.emission, "emission");
  same(back.film.emissionVariance, b.emissionVariance, "emissionVariance");
  same(back.film.scatteredVariance, b.scatteredVariance, "scatteredVariance");
  same(back.film.surfaceAlbedo, b.surfaceAlbedo, "surfaceAlbedo");
  same(back.film.surfaceNormal, b.surfaceNormal, "surfaceNormal");
  same(back.film.surfaceDepth, b.surfaceDepth, "surfaceDepth");
  EXPECT_EQ(back.film.sampleCount, b.sampleCount);
  int glowInFront = 0;
  for (size_t i = 0; i < b.albedo.size(); ++i) glowInFront += b.albedo[i] != b.surfaceAlbedo[i];
  EXPECT_GT(glowInFront, 0) << "the strand should cover some surface pixels";

  // The same file without one channel, and with a sample count that is not a count.
  auto in = OIIO::ImageInput::open((dir / "film.exr").string());
  ASSERT_TRUE(in);
  OIIO::ImageSpec spec = in->spec();
  std::vector<float> data(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, data.data()));
  in->close();
  auto rewrite = [&](const std::string& name, const OIIO::ImageSpec& outSpec, const std::vector<float>& pixels) {
    auto out = OIIO::ImageOutput::create("openexr");
    ASSERT_TRUE(out->open((dir / name).string(), outSpec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
    out->close();
  };
  int countChannel = 0;
  while (spec.channelnames[countChannel] != "ViewLayer.Sample Count.X") ++countChannel;
  std::vector<float> badCount = data;
  badCount[static_cast<size_t>(spec.nchannels) * (2 * 16 + 3) + countChannel] = -1.0f;  // pixel (3, 2)
  rewrite("badcount.exr", spec, badCount);
  OIIO::ImageSpec renamed = spec;
  for (std::string& name : renamed.channelnames)
    if (name == "ViewLayer.Surface Depth.Z") name = "ViewLayer.Other.Z";
  rewrite("missing.exr", renamed, data);
  auto errorOf = [&](const std::string& name) {
    try {
      readExr((dir / name).string());
    } catch (const GlowError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(errorOf("badcount.exr").find("samplecount of pixel (3, 2) is -1"), std::string::npos) << errorOf("badcount.exr");
  EXPECT_NE(errorOf("missing.exr").find("no channel 'ViewLayer.Surface Depth.Z'"), std::string::npos) << errorOf("missing.exr");
  EXPECT_NE(errorOf("absent.exr").find("cannot read"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PngOutput, IsToneMappedSrgb) {
  const fs::path dir = scratchDir("png");
  const std::string path = (dir / "out.png").string();
  FilmBuffers film;
  film.width = 3;
  film.height = 1;
  film.beauty = {0.0f, 0.0f, 0.0f, 0.18f, 0.18f, 0.18f, 1e6f, 1e6f, 1e6f};
  film.albedo = film.normal = FilmPlane<float>(9, 0.0f);
  film.depth = film.variance = FilmPlane<float>(3, 0.0f);
  film.sampleCount = FilmPlane<uint32_t>(3, 1);
  auto pixels = [&](const std::string& view) {
    writePng(path, film, {1.0, "", view, {}});
    auto in = OIIO::ImageInput::open(path);
    std::vector<unsigned char> px(9);
    EXPECT_TRUE(in && in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    return px;
  };
  // The built-in config's "Standard" view is the sRGB curve (IEC 61966-2-1), through OCIO's
  // Rec.709 -> ACES -> XYZ -> sRGB chain.
  const std::vector<unsigned char> standard = pixels("Standard");
  EXPECT_EQ(standard[0], 0);
  EXPECT_NEAR(standard[3], std::lround(255.0 * srgbEncode(0.18)), 1);  // 118
  EXPECT_EQ(standard[6], 255);
  // The default view, ACES 1.0 SDR video, maps middle grey darker and rolls highlights off to 1.
  const std::vector<unsigned char> aces = pixels("");
  EXPECT_EQ(aces[0], 0);
  EXPECT_LT(aces[3], standard[3] - 10);
  EXPECT_GE(aces[6], 250);
  EXPECT_THROW(pixels("No Such View"), GlowError);
  fs::remove_all(dir);
}

TEST(ImageOutput, AFailedWriteIsAnErrorAndLeavesNoFile) {
  const FilmBuffers film = smallFilm();
  const fs::path dir = scratchDir("fail");
  // A directory that does not exist.
  const std::string missing = (dir / "no" / "such" / "dir" / "out.exr").string();
  try {
    writeExr(missing, film, {});
    FAIL() << "writing into a missing directory succeeded";
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_THROW(writePng((dir / "nope" / "out.png").string(), film, {}), GlowError);
  // The target name is taken by a directory: refused (io/atomic_file.h's output rules), nothing written.
  fs::create_directories(dir / "taken.exr");
  EXPECT_THROW(writeExr((dir / "taken.exr").string(), film, {}), GlowError);
  EXPECT_TRUE(fs::is_directory(dir / "taken.exr"));
  EXPECT_EQ(strayFiles(dir, "taken.exr"), std::vector<std::string>{});
  fs::remove_all(dir);
}

// Runs a shell command, returning its exit status; output goes to `log`.
int run(const std::string& command, const fs::path& log) {
  const int status = std::system((command + " > " + log.string() + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(RenderCommand, WritesExrAndPngAndReportsTheRate) {
  const fs::path dir = scratchDir("cli");
  Scene scene = testing::materialsScene(16, 12);
  savePreset(scene, (dir / "scene.json").string());
  const int status = run(std::string(GLOW_CLI_PATH) + " render " + (dir / "scene.json").string() +
                             " --spp 2 --resolution 20x10 --threads 2 --seed 3 -o " + (dir / "out.exr").string() +
                             " --png " + (dir / "out.png").string(),
                         dir / "log.txt");
  const std::string log = readAll(dir / "log.txt");
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("Msamples/s"), std::string::npos) << log;
  EXPECT_NE(log.find("out.exr"), std::string::npos) << log;
  auto in = OIIO::ImageInput::open((dir / "out.exr").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 20);
  EXPECT_EQ(in->spec().height, 10);
  EXPECT_TRUE(fs::exists(dir / "out.png"));
  fs::remove_all(dir);
}

// docs/cli.md's exit codes: 0 for --help, 2 for a malformed command line (with the parser's
// message naming the option, also for a value out of range), 1 for an error found while running
// (`glow: error:`).
TEST(RenderCommand, ExitCodesTellAMalformedCommandLineFromAFailedRun) {
  const fs::path dir = scratchDir("exit");
  savePreset(testing::materialsScene(8, 6), (dir / "scene.json").string());
  const std::string render = std::string(GLOW_CLI_PATH) + " render ";
  EXPECT_EQ(run(render + "--help", dir / "log.txt"), 0) << readAll(dir / "log.txt");
  EXPECT_EQ(run(render + (dir / "scene.json").string() + " --spp 0 -o " + (dir / "a.exr").string(), dir / "log.txt"), 2);
  EXPECT_NE(readAll(dir / "log.txt").find("--spp"), std::string::npos) << readAll(dir / "log.txt");
  EXPECT_EQ(run(render + (dir / "scene.json").string() + " --no-such-option -o " + (dir / "a.exr").string(), dir / "log.txt"), 2);
  EXPECT_NE(readAll(dir / "log.txt").find("--no-such-option"), std::string::npos) << readAll(dir / "log.txt");
  EXPECT_EQ(run(render + (dir / "scene.json").string(), dir / "log.txt"), 2);  // -o is required
  EXPECT_EQ(run(render + (dir / "scene.json").string() + " --resolution 0x5 -o " + (dir / "a.exr").string(), dir / "log.txt"), 2);
  EXPECT_NE(readAll(dir / "log.txt").find("--resolution"), std::string::npos) << readAll(dir / "log.txt");
  EXPECT_EQ(run(render + (dir / "scene.json").string() + " -o " + (dir / "missing" / "a.exr").string(), dir / "log.txt"), 1);
  EXPECT_NE(readAll(dir / "log.txt").find("glow: error:"), std::string::npos) << readAll(dir / "log.txt");
  EXPECT_FALSE(fs::exists(dir / "a.exr"));
  fs::remove_all(dir);
}

// --denoise writes the denoised Combined and the raw Noisy Image; Open Image Denoise is refused before rendering in builds
// without it (and used, giving the same channels, in builds with it).
TEST(RenderCommand, DenoisesWithTheChosenDenoiser) {
  const fs::path dir = scratchDir("denoiser");
  savePreset(testing::materialsScene(16, 12), (dir / "scene.json").string());
  const std::string base = std::string(GLOW_CLI_PATH) + " render " + (dir / "scene.json").string() + " --spp 2 ";
  ASSERT_EQ(run(base + "--denoise --denoiser builtin -o " + (dir / "builtin.exr").string(), dir / "log.txt"), 0)
      << readAll(dir / "log.txt");
  auto in = OIIO::ImageInput::open((dir / "builtin.exr").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 29);  // 25 + Noisy Image.R/G/B/A
  in->close();
  const int status = run(base + "--denoise --denoiser oidn -o " + (dir / "oidn.exr").string(), dir / "log.txt");
  const std::string log = readAll(dir / "log.txt");
  if (openImageDenoiseAvailable()) {
    EXPECT_EQ(status, 0) << log;
    EXPECT_TRUE(fs::exists(dir / "oidn.exr"));
  } else {
    EXPECT_NE(status, 0);
    EXPECT_NE(log.find("no Open Image Denoise"), std::string::npos) << log;
    EXPECT_NE(log.find("GLOW_WITH_OIDN"), std::string::npos) << log;
    EXPECT_EQ(log.find("Msamples/s"), std::string::npos) << "refused only after rendering:\n" << log;
    EXPECT_FALSE(fs::exists(dir / "oidn.exr"));
  }
  fs::remove_all(dir);
}

TEST(RenderCommand, AFullDiskIsAClearErrorAndLeavesNoFile) {
  // A file-size limit makes the EXR writer's writes fail the way a full disk does (EFBIG instead
  // of ENOSPC; SIGXFSZ ignored so the write returns the error).
  const fs::path dir = scratchDir("full");
  Scene scene = testing::materialsScene(64, 64);
  savePreset(scene, (dir / "scene.json").string());
  const std::string command = "trap '' XFSZ; ulimit -f 4; " + std::string(GLOW_CLI_PATH) + " render " +
                              (dir / "scene.json").string() + " --spp 1 -o " + (dir / "out.exr").string();
  const int status = run("sh -c \"" + command + "\"", dir / "log.txt");
  const std::string log = readAll(dir / "log.txt");
  EXPECT_NE(status, 0) << log;
  EXPECT_NE(log.find("cannot write"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir / "out.exr"));
  std::vector<std::string> stray = strayFiles(dir);
  std::erase_if(stray, [](const std::string& f) { return f == "scene.json" || f == "log.txt"; });
  EXPECT_EQ(stray, std::vector<std::string>{});
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glow
