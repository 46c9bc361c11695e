// Environments (render/environment.h): the lat-long map round trip, importance sampling of an
// image against its pdf by chi-square, the pdf against the radiance it is built from, and an
// EXR written by OpenImageIO read back (render/image_input.h; its formats in image_input_test.cpp).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "support/chi_square.h"
#include "core/error.h"
#include "core/rng.h"
#include "render/environment.h"

namespace glow {
namespace {

using testing::chiSquareTest;

TEST(LatLong, MapsDirectionsAndBack) {
  Pcg32 rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 uv(rng.nextDouble(), 0.01 + 0.98 * rng.nextDouble());
    const Vec2 back = directionToLatLong(latLongToDirection(uv));
    EXPECT_NEAR(back.x, uv.x, 1e-9);
    EXPECT_NEAR(back.y, uv.y, 1e-9);
  }
  // The documented convention: image centre is -z, top row +y, u = 0.75 is +x.
  const Vec3 centre = latLongToDirection(Vec2(0.5, 0.5));
  EXPECT_NEAR(centre.z, -1.0, 1e-12);
  EXPECT_NEAR(latLongToDirection(Vec2(0.3, 0.0)).y, 1.0, 1e-12);
  EXPECT_NEAR(latLongToDirection(Vec2(0.75, 0.5)).x, 1.0, 1e-12);
}

// A small, very uneven sky: a bright sun-like texel, a gradient, and a black band.
ImageEnvironment testSky(double rotationDeg) {
  const int w = 16, h = 8;
  std::vector<float> px(3 * w * h);
  auto set = [&](int x, int y, Rgb c) {
    for (int k = 0; k < 3; ++k) px[3 * (y * w + x) + k] = static_cast<float>(c[k]);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) set(x, y, y == 5 ? Rgb(0.0) : Rgb(0.1 + x * 0.05, 0.2, 0.3 + y * 0.1));
  set(11, 2, Rgb(200.0, 180.0, 150.0));
  return makeImageEnvironment(w, h, std::move(px), 1.0, rotationDeg);
}

// Rotation about +y, as EnvironmentSettings::rotation_deg is documented to turn the image.
Vec3 rotateAboutY(const Vec3& d, double deg) {
  const double c = std::cos(glm::radians(deg)), s = std::sin(glm::radians(deg));
  return Vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
}

TEST(EnvironmentSampling, ImageDensityMatchesPdfByChiSquare) {
  // Bins are a 2 x 2 split of every texel in the image's own (u, v), so the expected mass of a
  // bin, the integral of pdf(omega) d omega = pdf(omega(u, v)) 2 pi^2 sin(pi v) du dv, is an
  // integral of a function that is smooth inside the bin.
  const int nu = 32, nv = 16;
  for (double rotation : {0.0, 73.0}) {
    const Environment env = testSky(rotation);
    const int n = 400000;
    std::vector<double> observed(nu * nv, 0.0), expected(nu * nv, 0.0);
    Pcg32 rng(2);
    int pdfMismatches = 0;
    for (int i = 0; i < n; ++i) {
      const auto s = sampleEnvironment(env, Vec2(rng.nextDouble(), rng.nextDouble()));
      ASSERT_TRUE(s.has_value());
      // The pdf of the sampled direction is the pdf the sampler reports, except where round-off
      // puts a sample on a texel edge and the lookup lands in the neighbour.
      if (std::abs(s->pdf - pdfEnvironment(env, s->wi)) > 1e-6 * s->pdf) ++pdfMismatches;
      const Vec2 uv = directionToLatLong(rotateAboutY(s->wi, -rotation));
      const int bu = std::min(static_cast<int>(uv.x * nu), nu - 1), bv = std::min(static_cast<int>(uv.y * nv), nv - 1);
      observed[bv * nu + bu] += 1.0;
    }
    EXPECT_LT(pdfMismatches, n / 10000);
    const int sub = 8;  // midpoint-rule nodes per bin side (the integrand is constant per bin)
    double total = 0.0;
    for (int bv = 0; bv < nv; ++bv)
      for (int bu = 0; bu < nu; ++bu) {
        double sum = 0.0;
        for (int i = 0; i < sub; ++i)
          for (int j = 0; j < sub; ++j) {
            const Vec2 uv((bu + (i + 0.5) / sub) / nu, (bv + (j + 0.5) / sub) / nv);
            const Vec3 w = rotateAboutY(latLongToDirection(uv), rotation);
            sum += pdfEnvironment(env, w) * 2.0 * kPi * kPi * std::sin(kPi * uv.y);
          }
        expected[bv * nu + bu] = sum / (sub * sub) / (nu * nv) * n;
        total += expected[bv * nu + bu];
      }
    EXPECT_NEAR(total, n, 1e-3 * n);
    const auto r = chiSquareTest(observed, expected);
    EXPECT_GT(r.pValue, 0.005) << "rotation " << rotation << ": " << r.describe();
  }
}

TEST(EnvironmentSampling, PdfFollowsRadiance) {
  // Texel (i, j) is drawn with probability proportional to mean(L) sin(theta_j) (theta_j its
  // centre), then uniformly in (u, v): so pdf(omega) = mean(L) sin(theta_j) / (Z sin theta) and
  // mean(L) / pdf = Z sin(theta) / sin(theta_j) for one constant Z.
  const Environment env = testSky(0.0);
  const int h = 8;
  Pcg32 rng(3);
  double Z = -1.0;
  for (int i = 0; i < 2000; ++i) {
    const auto s = sampleEnvironment(env, Vec2(rng.nextDouble(), rng.nextDouble()));
    const Vec2 uv = directionToLatLong(s->wi);
    const double thetaCentre = kPi * (std::floor(uv.y * h) + 0.5) / h;
    const double z = (s->radiance.x + s->radiance.y + s->radiance.z) / 3.0 / s->pdf * std::sin(thetaCentre) /
                     std::sin(kPi * uv.y);
    if (Z < 0) Z = z;
    EXPECT_NEAR(z, Z, 1e-6 * Z);
  }
}

TEST(EnvironmentSampling, ConstantEnvironmentIsUniformAndBlackIsSkipped) {
  const Environment white = ConstantEnvironment{Rgb(2.0)};
  const auto s = sampleEnvironment(white, Vec2(0.3, 0.7));
  ASSERT_TRUE(s.has_value());
  EXPECT_DOUBLE_EQ(s->pdf, 1.0 / (4.0 * kPi));
  EXPECT_EQ(s->radiance, Rgb(2.0));
  EXPECT_FALSE(isBlack(white));
  const Environment black = ConstantEnvironment{Rgb(0.0)};
  EXPECT_TRUE(isBlack(black));
  EXPECT_FALSE(sampleEnvironment(black, Vec2(0.5)).has_value());
}

// The built-in studio (EnvironmentSettings::studio): neutral, lit from above the camera's side,
// scaled by intensity, and importance-sampled like any image (its pdf agrees with pdfEnvironment).
TEST(EnvironmentStudio, IsNeutralBrightAboveAndSampledByItsPdf) {
  EnvironmentSettings settings;
  settings.studio = true;
  settings.color = Vec3(5.0, 0.0, 0.0);  // ignored by the studio
  const Environment studio = makeEnvironment(settings, "");
  ASSERT_TRUE(std::holds_alternative<ImageEnvironment>(studio));
  for (const Vec3& d : {Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(1, 0.1, 0), glm::normalize(Vec3(-0.55, 0.75, 0.65))}) {
    const Rgb c = evalEnvironment(studio, d);
    EXPECT_EQ(c.x, c.y);
    EXPECT_EQ(c.y, c.z);
    EXPECT_GT(c.x, 0.0) << "no direction is black";
  }
  // The key light, above and behind a camera looking along -z, outshines the floor below.
  EXPECT_GT(evalEnvironment(studio, glm::normalize(Vec3(-0.55, 0.75, 0.65))).x, 20.0 * evalEnvironment(studio, Vec3(0, -1, 0)).x);
  settings.intensity = 2.0;
  EXPECT_DOUBLE_EQ(evalEnvironment(makeEnvironment(settings, ""), Vec3(0, 1, 0)).x, 2.0 * evalEnvironment(studio, Vec3(0, 1, 0)).x);
  Pcg32 rng(9);
  for (int i = 0; i < 500; ++i) {
    const auto s = sampleEnvironment(studio, Vec2(rng.nextDouble(), rng.nextDouble()));
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->pdf, pdfEnvironment(studio, s->wi), 1e-9 * s->pdf);
  }
}

TEST(EnvironmentImage, ReadsAnExrWrittenByOpenImageIO) {
  const std::string path = (std::filesystem::temp_directory_path() / "glow_env_test.exr").string();
  const int w = 8, h = 4;
  std::vector<float> data(w * h * 3, 0.25f);
  data[(1 * w + 6) * 3 + 0] = 40.0f;  // one red hot texel
  {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::FLOAT)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, data.data()));
    out->close();
  }
  EnvironmentSettings settings;
  settings.image = path;
  settings.intensity = 2.0;
  const Environment env = makeEnvironment(settings, path);
  const Vec3 hot = latLongToDirection(Vec2((6 + 0.5) / w, (1 + 0.5) / h));
  EXPECT_NEAR(evalEnvironment(env, hot).x, 80.0, 1e-5);
  EXPECT_NEAR(evalEnvironment(env, -hot).y, 0.5, 1e-6);
  std::filesystem::remove(path);
  EXPECT_THROW(makeEnvironment(settings, "/nonexistent/sky.hdr"), GlowError);
}

}  // namespace
}  // namespace glow

namespace glow {
namespace {

// Issue 14: an environment image carries an input colour space. An 8-bit PNG sky of code value
// 124 (0.486 as a fraction) is sRGB-encoded: it must light the scene as its linear equivalent,
// ((124/255 + 0.055) / 1.055)^2.4 = 0.2016 (IEC 61966-2-1), not 0.486. Float images are linear.
TEST(EnvironmentColourSpace, SrgbImagesAreLinearisedAndFloatImagesAreNot) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("glow_env_cs_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, OIIO::TypeDesc type, const void* pixels) {
    auto out = OIIO::ImageOutput::create(name);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open((dir / name).string(), OIIO::ImageSpec(8, 4, 3, type)));
    ASSERT_TRUE(out->write_image(type, pixels));
    out->close();
  };
  const std::vector<unsigned char> bytes(8 * 4 * 3, 124);
  const std::vector<float> floats(8 * 4 * 3, 0.2f);
  write("sky.png", OIIO::TypeDesc::UINT8, bytes.data());
  write("sky.exr", OIIO::TypeDesc::FLOAT, floats.data());
  const double linear = std::pow((124.0 / 255.0 + 0.055) / 1.055, 2.4);
  const Vec3 up(0.0, 1.0, 0.0);
  EnvironmentSettings s;
  const Rgb png = evalEnvironment(makeEnvironment(s, (dir / "sky.png").string()), up);
  const Rgb exr = evalEnvironment(makeEnvironment(s, (dir / "sky.exr").string()), up);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(png[c], linear, 2e-3) << "the sRGB curve undone";
    EXPECT_NEAR(exr[c], 0.2, 1e-4) << "float: already linear";
  }
  // The preset's key overrides the file: "Raw" reads the code values as they are.
  s.colour_space = "Raw";
  EXPECT_NEAR(evalEnvironment(makeEnvironment(s, (dir / "sky.png").string()), up).x, 124.0 / 255.0, 1e-4);
  s.colour_space = "ACEScg";  // a wider gamut: a grey stays grey
  const Rgb acescg = evalEnvironment(makeEnvironment(s, (dir / "sky.exr").string()), up);
  EXPECT_NEAR(acescg.x, 0.2, 2e-3);
  EXPECT_NEAR(acescg.y, 0.2, 2e-3);
  s.colour_space = "Rec.2020-ish";
  try {
    makeEnvironment(s, (dir / "sky.png").string());
    ADD_FAILURE() << "an unknown colour space was accepted";
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("\"Rec.2020-ish\" is not a colour space"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"sRGB\""), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace glow
