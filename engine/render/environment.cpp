#include "render/environment.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "io/file_access.h"
#include "render/colour_config.h"
#include "render/image_input.h"
#include "render/sampling.h"

namespace glow {

Vec2 directionToLatLong(const Vec3& d) {
  const double phi = std::atan2(d.x, -d.z);
  const double theta = std::acos(std::clamp(d.y, -1.0, 1.0));
  return Vec2(0.5 + phi / (2.0 * kPi), theta / kPi);
}

Vec3 latLongToDirection(const Vec2& uv) {
  const double phi = 2.0 * kPi * (uv.x - 0.5), theta = kPi * uv.y;
  const double sinTheta = std::sin(theta);
  return Vec3(sinTheta * std::sin(phi), std::cos(theta), -sinTheta * std::cos(phi));
}

namespace {

Vec3 rotateY(const Vec3& d, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
}

// Image lookups are nearest-pixel, so the radiance is exactly the piecewise-constant function
// the sampling distribution was built from (its pdf is then proportional to what it samples).
Rgb texel(const ImageEnvironment& e, size_t pixel) {
  const float* p = &e.texels[3 * pixel];
  return Rgb(p[0], p[1], p[2]) * e.intensity;
}

Rgb lookup(const ImageEnvironment& e, const Vec2& uv) {
  const int x = std::clamp(static_cast<int>(uv.x * e.width), 0, e.width - 1);
  const int y = std::clamp(static_cast<int>(uv.y * e.height), 0, e.height - 1);
  return texel(e, static_cast<size_t>(y) * e.width + x);
}

}  // namespace

ImageEnvironment makeImageEnvironment(int width, int height, std::vector<float> texels, double intensity,
                                      double rotationDeg) {
  ImageEnvironment e;
  e.width = width;
  e.height = height;
  e.texels = std::move(texels);
  e.intensity = intensity;
  e.rotation = glm::radians(rotationDeg);
  // Density over (u, v) proportional to the channel mean times sin(theta), the Jacobian of the
  // lat-long map, so directions are drawn in proportion to radiance per solid angle.
  std::vector<double> f(static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const double sinTheta = std::sin(kPi * (y + 0.5) / height);
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      const Rgb c = texel(e, i);
      f[i] = (c.x + c.y + c.z) / 3.0 * sinTheta;
    }
  }
  e.distribution = std::make_shared<PiecewiseConstant2D>(f, width, height);
  return e;
}

namespace {

// The image's input colour space: the preset's key, else the file's metadata (image_input.h),
// else what its pixel type implies.
std::string inputColourSpace(const InputImage& image, const EnvironmentSettings& s, const ColourConfig& config) {
  if (!s.colour_space.empty()) return s.colour_space;
  if (image.colourSpace == "sRGB") return config.srgbSpace();
  if (image.colourSpace == "Linear") return config.workingSpace();
  // Untagged: integer images are display-encoded (sRGB), float ones scene-linear.
  return image.floatingPoint ? config.workingSpace() : config.srgbSpace();
}

}  // namespace

std::vector<float> studioRadiance(int width, int height) {
  struct SoftLight {
    Vec3 direction;   // towards the light
    double radius;    // angular radius [rad]
    double radiance;
  };
  // The camera of a new scene looks along -z, so +z is behind it: the key comes from above the
  // camera's left, the fill from the right, the rim from behind the subject.
  const SoftLight lights[] = {{glm::normalize(Vec3(-0.55, 0.75, 0.65)), glm::radians(18.0), 9.0},
                              {glm::normalize(Vec3(0.85, 0.25, 0.45)), glm::radians(24.0), 2.5},
                              {glm::normalize(Vec3(0.1, 0.55, -1.0)), glm::radians(14.0), 5.0}};
  std::vector<float> out(3 * static_cast<size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const Vec3 d = latLongToDirection(Vec2((x + 0.5) / width, (y + 0.5) / height));
      // Backdrop: 0.5 at the zenith falling to 0.3 at the horizon; a 0.12 floor below it, blended
      // over a few degrees so the horizon has no hard edge to alias.
      const double sky = 0.3 + 0.2 * std::max(d.y, 0.0);
      const double blend = std::clamp(0.5 + d.y / 0.1, 0.0, 1.0);
      double value = 0.12 + (sky - 0.12) * blend;
      for (const SoftLight& l : lights) {
        const double angle = std::acos(std::clamp(glm::dot(d, l.direction), -1.0, 1.0));
        const double edge = std::clamp((l.radius - angle) / (0.35 * l.radius) + 0.5, 0.0, 1.0);
        value += l.radiance * edge * edge * (3.0 - 2.0 * edge);  // smoothstep falloff
      }
      float* texel = &out[3 * (static_cast<size_t>(y) * width + x)];
      texel[0] = texel[1] = texel[2] = static_cast<float>(value);
    }
  return out;
}

Environment makeEnvironment(const EnvironmentSettings& s, const std::string& imagePath) {
  if (s.studio)
    return makeImageEnvironment(kStudioWidth, kStudioHeight, studioRadiance(kStudioWidth, kStudioHeight), s.intensity,
                                s.rotation_deg);
  if (imagePath.empty()) return ConstantEnvironment{s.color * s.intensity};
  // Through the checked place for user paths first: a reader would wait on a FIFO for ever.
  if (pathKind(imagePath) != PathKind::RegularFile)
    failPath(imagePath, "the environment image is not a regular file (" + describeKind(imagePath) + ")");
  InputImage image = readImageFile(imagePath);
  const int w = image.width, h = image.height;
  // To glow's working space (linear Rec.709) through OCIO, from the image's input colour space.
  const std::shared_ptr<const ColourConfig> config = ColourConfig::active();
  const std::string space = inputColourSpace(image, s, *config);
  std::vector<float>& rgb = image.rgb;
  try {
    config->toWorkingSpace(space, rgb);
  } catch (const GlowError& e) {
    throw GlowError("environment image " + imagePath + ": " + e.what());
  }
  // Non-finite or negative texels would poison every path that sees them.
  for (float& c : rgb) c = std::isfinite(c) ? std::max(c, 0.0f) : 0.0f;
  return makeImageEnvironment(w, h, std::move(rgb), s.intensity, s.rotation_deg);
}

namespace {

struct Evaluator {
  const Vec3& d;
  Rgb operator()(const ConstantEnvironment& e) const { return e.radiance; }
  Rgb operator()(const ImageEnvironment& e) const {
    return lookup(e, directionToLatLong(rotateY(d, -e.rotation)));
  }
};

struct Sampler2D {
  const Vec2& u;
  std::optional<EnvironmentSample> operator()(const ConstantEnvironment& e) const {
    if (isBlack(e.radiance)) return std::nullopt;
    return EnvironmentSample{sampleUniformSphere(u), e.radiance, kUniformSpherePdf};
  }
  std::optional<EnvironmentSample> operator()(const ImageEnvironment& e) const {
    const PiecewiseConstant2D::Sample s = e.distribution->sample(u);
    const double sinTheta = std::sin(kPi * s.uv.y);
    if (s.pdf <= 0.0 || sinTheta <= 0.0) return std::nullopt;
    // p(omega) = p(u, v) / (2 pi^2 sin theta) , the lat-long map's Jacobian
    const double pdf = s.pdf / (2.0 * kPi * kPi * sinTheta);
    return EnvironmentSample{rotateY(latLongToDirection(s.uv), e.rotation), lookup(e, s.uv), pdf};
  }
};

struct Density {
  const Vec3& d;
  double operator()(const ConstantEnvironment& e) const { return isBlack(e.radiance) ? 0.0 : kUniformSpherePdf; }
  double operator()(const ImageEnvironment& e) const {
    const Vec2 uv = directionToLatLong(rotateY(d, -e.rotation));
    const double sinTheta = std::sin(kPi * uv.y);
    if (sinTheta <= 0.0) return 0.0;
    return e.distribution->pdf(uv) / (2.0 * kPi * kPi * sinTheta);
  }
};

}  // namespace

Rgb evalEnvironment(const Environment& env, const Vec3& direction) {
  return std::visit(Evaluator{direction}, env);
}

std::optional<EnvironmentSample> sampleEnvironment(const Environment& env, const Vec2& u) {
  return std::visit(Sampler2D{u}, env);
}

double pdfEnvironment(const Environment& env, const Vec3& direction) {
  return std::visit(Density{direction}, env);
}

bool isBlack(const Environment& env) {
  if (const auto* c = std::get_if<ConstantEnvironment>(&env)) return isBlack(c->radiance);
  return std::get<ImageEnvironment>(env).distribution->integral() <= 0.0;
}

}  // namespace glow
