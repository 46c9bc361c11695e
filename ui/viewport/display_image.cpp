#include "viewport/display_image.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "render/srgb.h"

namespace glow::ui {

namespace {

// sRGB encoding of the albedo through a table: the UI thread converts a whole frame when one
// arrives, and a std::pow per channel would be most of the cost (render/srgb.h srgbEncode, within
// one level).
struct SrgbTable {
  std::array<uint8_t, 4097> table{};
  SrgbTable() {
    for (size_t i = 0; i < table.size(); ++i) table[i] = static_cast<uint8_t>(std::lround(255.0 * srgbEncode(i / 4096.0)));
  }
  uint8_t operator()(double linear) const {
    const double v = std::clamp(std::isfinite(linear) ? linear : 0.0, 0.0, 1.0);
    return table[static_cast<size_t>(v * 4096.0 + 0.5)];
  }
};
const SrgbTable kSrgb;

uint8_t byte(double display) { return static_cast<uint8_t>(std::lround(255.0 * std::clamp(display, 0.0, 1.0))); }

}  // namespace

std::vector<uint8_t> displayPixels(const LiveFrame& frame, DisplayBuffer buffer, const DisplayTransform& display,
                                   double exposure) {
  const FilmBuffers& f = *frame.film;
  const size_t n = static_cast<size_t>(f.width) * f.height;
  std::vector<uint8_t> rgba(n * 4, 255);
  std::span<const float> rgb = f.beauty;
  if (buffer == DisplayBuffer::Denoised && frame.denoised && frame.denoised->size() == n * 3) rgb = *frame.denoised;
  // The beauty as the quick-look PNG shows it (DisplayTransform::encode; NaN is black).
  std::vector<uint8_t> shown;
  if (buffer == DisplayBuffer::Beauty || buffer == DisplayBuffer::Denoised) shown = display.encode(rgb, exposure);
  double maxDepth = 0.0;
  if (buffer == DisplayBuffer::Depth)
    for (float d : f.depth)
      if (std::isfinite(d)) maxDepth = std::max(maxDepth, double(d));
  for (size_t i = 0; i < n; ++i) {
    uint8_t* out = &rgba[i * 4];
    switch (buffer) {
      case DisplayBuffer::Beauty:
      case DisplayBuffer::Denoised:
        for (int k = 0; k < 3; ++k) out[k] = shown[3 * i + k];
        break;
      case DisplayBuffer::Albedo:
        for (int k = 0; k < 3; ++k) out[k] = kSrgb(f.albedo[3 * i + k]);
        break;
      case DisplayBuffer::Normal:
        for (int k = 0; k < 3; ++k) out[k] = byte(0.5 * f.normal[3 * i + k] + 0.5);
        break;
      case DisplayBuffer::Depth: {
        const double d = f.depth[i];
        const uint8_t v = std::isfinite(d) && maxDepth > 0.0 ? byte(1.0 - d / maxDepth) : 0;
        out[0] = out[1] = out[2] = v;
        break;
      }
      case DisplayBuffer::Sharpness: break;  // drawn from the sharpness view instead
    }
  }
  return rgba;
}

}  // namespace glow::ui
