#pragma once
// The storage of the denoiser's per-pixel buffers.
#include <cstddef>
#include <vector>

#include "render/denoiser.h"

namespace glow::denoiser {

// Readable elements before a plane's first pixel and after its last: the farthest tap of the
// last a-trous level, 2 * 2^(kMaxDenoiserIterations - 1) pixels away.
inline constexpr ptrdiff_t kPlaneMargin = ptrdiff_t{2} << (kMaxDenoiserIterations - 1);

// One value per pixel, row-major, indexed from the first pixel. A tap left or right of the
// image reads, instead of a branch or a clamped index, a value of the neighbouring row or of
// the margin (zero or left from a larger image, always finite) and zeroes its weight: the row
// loops stay straight-line code that vectorises.
template <typename T>
class Plane {
 public:
  void resize(size_t pixels) {
    storage_.resize(pixels + 2 * kPlaneMargin);
    pixels_ = pixels;
  }
  size_t size() const { return pixels_; }
  T& operator[](ptrdiff_t p) { return storage_[p + kPlaneMargin]; }
  const T& operator[](ptrdiff_t p) const { return storage_[p + kPlaneMargin]; }

 private:
  std::vector<T> storage_;
  size_t pixels_ = 0;
};

}  // namespace glow::denoiser
