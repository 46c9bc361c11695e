#pragma once
// Light from infinitely far away (scene/render_settings.h EnvironmentSettings): a constant
// colour, a lat-long HDR image (EXR, Radiance HDR or PNG: render/image_input.h), or the built-in
// studio (a lat-long image Glow makes itself); images are importance-sampled through a 2D
// piecewise-constant distribution over their pixels (pbrt-v4 section 12.5.2, ImageInfiniteLight).
//
// Lat-long convention (y up): image column u in [0,1) is the azimuth phi = 2 pi (u - 1/2) about
// +y measured from -z towards +x, row v the polar angle theta = pi v from +y, so the image centre
// is the -z direction and the top row the zenith. rotation_deg turns the image about +y.
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "render/distribution.h"
#include "render/rgb.h"
#include "scene/render_settings.h"

namespace glow {

struct ConstantEnvironment {
  Rgb radiance{0.0};
};

struct ImageEnvironment {
  int width = 0;
  int height = 0;
  // The image's linear RGB, three floats a pixel, row-major from the top row: its own precision
  // (an 8k x 4k sky is 400 MB of them, where doubles took twice that beside the file's copy).
  std::vector<float> texels;
  double intensity = 1.0;  // radiance = texel * intensity
  double rotation = 0.0;   // radians about +y
  // Shared so copying the environment (it lives in the RenderScene) is cheap.
  std::shared_ptr<const PiecewiseConstant2D> distribution;
};

using Environment = std::variant<ConstantEnvironment, ImageEnvironment>;

struct EnvironmentSample {
  Vec3 wi{0.0};  // direction towards the environment
  Rgb radiance{0.0};
  double pdf = 0.0;  // solid angle
};

// `imagePath` is the resolved path of settings.image (empty for a constant colour; ignored with
// settings.studio). Throws GlowError when the image cannot be read.
Environment makeEnvironment(const EnvironmentSettings& settings, const std::string& imagePath);
// An image environment from linear RGB texels already in memory (3 a pixel, finite and >= 0:
// images, the studio, tests), radiance texel * intensity.
ImageEnvironment makeImageEnvironment(int width, int height, std::vector<float> texels, double intensity,
                                      double rotationDeg);

Rgb evalEnvironment(const Environment& env, const Vec3& direction);
std::optional<EnvironmentSample> sampleEnvironment(const Environment& env, const Vec2& u);
double pdfEnvironment(const Environment& env, const Vec3& direction);
// The built-in studio's radiance (intensity 1) as a lat-long image of width x height: a grey
// backdrop brighter towards the zenith, a darker floor, and three soft round lights (key above
// the camera's side, fill to the right, rim behind), all neutral (R = G = B).
std::vector<float> studioRadiance(int width, int height);
inline constexpr int kStudioWidth = 1024, kStudioHeight = 512;  // fine enough that the backdrop shows no bands

// True when the environment emits nothing, so light sampling can skip it.
bool isBlack(const Environment& env);

// The lat-long map of the convention above, exposed for the tests.
Vec2 directionToLatLong(const Vec3& direction);  // (u, v) in [0,1]^2
Vec3 latLongToDirection(const Vec2& uv);

}  // namespace glow
