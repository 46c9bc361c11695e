// Gas presets and their colours (MODEL.md section 2, "Gases"): the colour matching fit against
// the CIE 1931 table, and every preset's chromaticity computed from its lines.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "discharge/colour.h"
#include "discharge/gas.h"

namespace glow {
namespace {

// CIE 1931 2-degree table values (CIE 15:2004, table T.4) at a few wavelengths.
struct CieSample {
  double wavelength, x, y, z;
};
constexpr CieSample kCie1931[] = {
    {450.0, 0.33620, 0.03800, 1.77211}, {500.0, 0.00490, 0.32300, 0.27200},
    {555.0, 0.51205, 1.00000, 0.00575}, {600.0, 1.06220, 0.63100, 0.00080},
    {650.0, 0.28350, 0.10700, 0.00000},
};

TEST(Colour, MatchingFunctionFitFollowsTheCieTable) {
  // Wyman et al. report the multi-lobe fit within a few percent of the peak values.
  for (const CieSample& c : kCie1931) {
    const Vec3 fit = cieColourMatching(c.wavelength);
    EXPECT_NEAR(fit.x, c.x, 0.04) << c.wavelength;
    EXPECT_NEAR(fit.y, c.y, 0.04) << c.wavelength;
    EXPECT_NEAR(fit.z, c.z, 0.06) << c.wavelength;
  }
}

TEST(Colour, SrgbMatricesAreInverseAndWhiteIsD65) {
  const Vec3 xyz(0.3, 0.5, 0.2);
  const Vec3 back = linearSrgbToXyz(xyzToLinearSrgb(xyz));
  EXPECT_NEAR(glm::length(back - xyz), 0.0, 1e-6);
  // sRGB white (1, 1, 1) is D65: x = 0.3127, y = 0.3290 (IEC 61966-2-1).
  const Vec2 white = chromaticity(linearSrgbToXyz(Vec3(1.0)));
  EXPECT_NEAR(white.x, 0.3127, 1e-4);
  EXPECT_NEAR(white.y, 0.3290, 1e-4);
}

TEST(Colour, GamutMappingKeepsLuminanceAndHue) {
  // A 520 nm line is far outside sRGB: mapped colour non-negative, same luminance, same
  // direction from the white point in xy.
  const EmissionLine line{520.0, 1.0};
  const Vec3 xyz = lineSpectrumXyz({&line, 1});
  const Vec3 raw = xyzToLinearSrgb(xyz);
  ASSERT_LT(std::min({raw.x, raw.y, raw.z}), 0.0);
  const Vec3 mapped = desaturateIntoGamut(raw);
  EXPECT_GE(std::min({mapped.x, mapped.y, mapped.z}), -1e-12);
  EXPECT_NEAR(linearSrgbToXyz(mapped).y, xyz.y, 1e-6 * xyz.y);  // the matrices have 7 digits
  const Vec2 white(0.3127, 0.3290);
  const Vec2 a = glm::normalize(chromaticity(xyz) - white);
  const Vec2 b = glm::normalize(chromaticity(linearSrgbToXyz(mapped)) - white);
  EXPECT_NEAR(glm::dot(a, b), 1.0, 1e-6);
}

Vec2 gasChromaticity(const std::string& name) {
  const Gas& gas = GasLibrary::builtin().find(name);
  const Vec2 xy = chromaticity(linearSrgbToXyz(gas.colour));
  std::printf("[ gas   ] %-14s rgb (%.3f, %.3f, %.3f)  xy (%.3f, %.3f)\n", name.c_str(), gas.colour.x,
              gas.colour.y, gas.colour.z, xy.x, xy.y);
  return xy;
}

TEST(GasColour, EveryPresetIsNormalisedAndNonNegative) {
  const GasLibrary& gases = GasLibrary::builtin();
  for (const char* name : {"neon", "argon", "helium", "krypton", "xenon", "hydrogen", "nitrogen", "air",
                           "mercury-argon"}) {
    const Gas& gas = gases.find(name);
    EXPECT_GE(std::min({gas.colour.x, gas.colour.y, gas.colour.z}), 0.0) << name;
    EXPECT_DOUBLE_EQ(std::max({gas.colour.x, gas.colour.y, gas.colour.z}), 1.0) << name;
    EXPECT_GT(gas.townsendA, 0.0) << name;
    EXPECT_GT(gas.townsendB, 0.0) << name;
    gasChromaticity(name);
  }
}

// Reference: neon signs are red-orange (MODEL.md section 2; the issue asks CIE x > 0.55).
TEST(GasColour, NeonIsRedOrange) {
  const Vec2 xy = gasChromaticity("neon");
  EXPECT_GT(xy.x, 0.55);
  const Vec3 c = GasLibrary::builtin().find("neon").colour;
  EXPECT_EQ(c.x, 1.0);  // red dominates
  EXPECT_GT(c.y, c.z);  // towards orange, not magenta
}

// Reference: argon glows violet-lavender and xenon blue-lavender (MODEL.md section 2; the
// issue asks x < 0.3 for both).
TEST(GasColour, ArgonAndXenonAreBluish) {
  for (const char* name : {"argon", "xenon"}) {
    const Vec2 xy = gasChromaticity(name);
    EXPECT_LT(xy.x, 0.3) << name;
    EXPECT_LT(xy.y, 0.3) << name;
    EXPECT_EQ(GasLibrary::builtin().find(name).colour.z, 1.0) << name;  // blue dominates
  }
}

// Reference: a hydrogen tube is pink-magenta (MODEL.md section 2): red H-alpha with blue
// H-beta/H-gamma, so red and blue both exceed green, and xy lies below the white point
// toward the line of purples.
TEST(GasColour, HydrogenIsPinkMagenta) {
  const Vec2 xy = gasChromaticity("hydrogen");
  const Vec3 c = GasLibrary::builtin().find("hydrogen").colour;
  EXPECT_GT(c.x, c.y);
  EXPECT_GT(c.z, 2.0 * c.y);
  EXPECT_GT(xy.x, 0.3127);
  EXPECT_LT(xy.y, 0.28);
}

// Reference: mercury-argon ("blue" sign tubes) is blue (MODEL.md section 2, "mercury light
// blue"): Hg 435.8 and 404.7 nm dominate, 546.1 nm adds green.
TEST(GasColour, MercuryArgonIsBlue) {
  const Vec2 xy = gasChromaticity("mercury-argon");
  const Vec3 c = GasLibrary::builtin().find("mercury-argon").colour;
  EXPECT_EQ(c.z, 1.0);
  EXPECT_LT(xy.x, 0.25);
  EXPECT_LT(xy.y, 0.25);
}

// Reference: helium is peach-pink (MODEL.md section 2): red dominates, with green and blue both
// present (a pale, warm pink rather than a saturated red), warmer than white.
TEST(GasColour, HeliumIsPeachPink) {
  const Vec2 xy = gasChromaticity("helium");
  const Vec3 c = GasLibrary::builtin().find("helium").colour;
  EXPECT_EQ(c.x, 1.0);
  EXPECT_GT(c.y, 0.2);
  EXPECT_GT(c.z, 0.2);
  EXPECT_GT(xy.x, 0.35);
}

std::string loadError(const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / "glow_gases_test.json").string();
  std::ofstream(path) << text;
  try {
    GasLibrary::load(path);
  } catch (const GlowError& e) {
    return e.what();
  }
  return "";
}

TEST(GasLibraryFile, StrictErrorsNameTheJsonPath) {
  const std::string head = R"({"format": "glow-gases", "version": 1, "gases": {"x": {)";
  const std::string good = R"("townsend_A_per_cm_torr": 1, "townsend_B_V_per_cm_torr": 1, "lines": [[500, 1]])";
  EXPECT_EQ(loadError(head + good + "}}}"), "");
  EXPECT_NE(loadError(head + good + R"(, "colour": [1, 0, 0]}}})").find("$.gases.x.colour"), std::string::npos);
  EXPECT_NE(loadError(head + R"("townsend_A_per_cm_torr": 1, "lines": [[500, 1]]}}})").find("required"),
            std::string::npos);
  EXPECT_NE(loadError(head + R"("townsend_A_per_cm_torr": 1, "townsend_B_V_per_cm_torr": 1, "lines": [[50, 1]]}}})")
                .find("$.gases.x.lines[0][0]"),
            std::string::npos);
  EXPECT_NE(loadError(R"({"format": "other", "version": 1, "gases": {}})").find("format"), std::string::npos);
  EXPECT_NE(loadError("{").find("invalid JSON"), std::string::npos);
  EXPECT_NE(GasLibrary::load(std::string(GLOW_RESOURCE_DIR) + "/gases.json").tryFind("neon"), nullptr);
  EXPECT_THROW(GasLibrary::builtin().find("unobtainium"), GlowError);
}

TEST(GasLibraryFile, TownsendUnitsAreConverted) {
  // Neon: A = 4 /(cm Torr) = 4 * 100 / 133.322 /(m Pa) = 3.0001 /(m Pa).
  EXPECT_NEAR(GasLibrary::builtin().find("neon").townsendA, 400.0 / (101325.0 / 760.0), 1e-12);
}

}  // namespace
}  // namespace glow
