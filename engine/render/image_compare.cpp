#include "render/image_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "core/colormap.h"
#include "core/error.h"

namespace glow {

namespace {

void requireSameSize(const DisplayImage& a, const DisplayImage& b) {
  if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size())
    throw GlowError("cannot compare a " + std::to_string(a.width) + "x" + std::to_string(a.height) + " image with a " +
                    std::to_string(b.width) + "x" + std::to_string(b.height) + " one");
}

int pixelDifference(const DisplayImage& a, const DisplayImage& b, size_t i) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c])));
  return d;
}

}  // namespace

DisplayImage differenceImage(const DisplayImage& a, const DisplayImage& b, double gain) {
  requireSameSize(a, b);
  DisplayImage out{a.width, a.height, std::vector<unsigned char>(a.rgb.size()), a.display};
  const size_t n = static_cast<size_t>(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    const Vec3 c = viridis(std::min(1.0, pixelDifference(a, b, i) / 255.0 * gain));
    for (int k = 0; k < 3; ++k) out.rgb[3 * i + k] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(c[k], 0.0, 1.0)));
  }
  return out;
}

DisplayImage splitImage(const DisplayImage& a, const DisplayImage& b, double divider) {
  requireSameSize(a, b);
  DisplayImage out = a;
  const int column = static_cast<int>(std::lround(std::clamp(divider, 0.0, 1.0) * a.width));
  for (int y = 0; y < a.height; ++y)
    for (int x = column; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const size_t i = 3 * (static_cast<size_t>(y) * a.width + x) + c;
        out.rgb[i] = b.rgb[i];
      }
  return out;
}

DisplayImage nearestResized(const DisplayImage& image, int width, int height) {
  DisplayImage out{width, height, std::vector<unsigned char>(static_cast<size_t>(width) * height * 3), {}};
  for (int y = 0; y < height; ++y) {
    const int sy = std::min(image.height - 1, static_cast<int>((y + 0.5) * image.height / height));
    for (int x = 0; x < width; ++x) {
      const int sx = std::min(image.width - 1, static_cast<int>((x + 0.5) * image.width / width));
      for (int c = 0; c < 3; ++c)
        out.rgb[3 * (static_cast<size_t>(y) * width + x) + c] = image.rgb[3 * (static_cast<size_t>(sy) * image.width + sx) + c];
    }
  }
  return out;
}

bool sameFrame(const DisplayImage& a, const DisplayImage& b) {
  if (a.width < 1 || a.height < 1 || b.width < 1 || b.height < 1) return false;
  // |a.w / a.h - b.w / b.h| times the larger height, at most one pixel.
  return std::abs(double(a.width) * b.height - double(b.width) * a.height) <= std::min(a.height, b.height);
}

double maxDifference(const DisplayImage& a, const DisplayImage& b) {
  requireSameSize(a, b);
  int d = 0;
  for (size_t i = 0; i < static_cast<size_t>(a.width) * a.height; ++i) d = std::max(d, pixelDifference(a, b, i));
  return d / 255.0;
}

}  // namespace glow
