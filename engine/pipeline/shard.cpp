#include "pipeline/shard.h"

#include <sstream>

#include "core/error.h"

namespace glow {

Shard parseShard(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  long long i = -1, n = 0;
  char slash = 0, extra = 0;
  if (!(in >> i >> slash >> n) || slash != '/' || (in >> extra) || n < 1 || n > 1'000'000 || i < 0 || i >= n)
    throw GlowError(option + ": expected I/N with 0 <= I < N <= 1000000 (shard I of N, counted from 0), got \"" +
                    text + "\"");
  return {static_cast<int>(i), static_cast<int>(n)};
}

std::vector<size_t> shardPoints(size_t pointCount, const Shard& shard) {
  std::vector<size_t> points;
  for (size_t p = static_cast<size_t>(shard.index); p < pointCount; p += static_cast<size_t>(shard.count))
    points.push_back(p);
  return points;
}

PixelBounds tileBounds(int width, int height, const Shard& shard) {
  if (shard.count > height)
    throw GlowError("--tile: " + std::to_string(shard.count) + " tiles of whole rows do not fit a frame " +
                    std::to_string(height) + " pixels high");
  const auto row = [&](int i) { return static_cast<int>(static_cast<long long>(i) * height / shard.count); };
  return {0, row(shard.index), width, row(shard.index + 1)};
}

PixelBounds parsePixelBounds(const std::string& text, int width, int height, const std::string& option) {
  std::istringstream in(text);
  PixelBounds b;
  char c1 = 0, c2 = 0, c3 = 0, extra = 0;
  const bool parsed = static_cast<bool>(in >> b.x0 >> c1 >> b.y0 >> c2 >> b.x1 >> c3 >> b.y1) && c1 == ',' &&
                      c2 == ',' && c3 == ',' && !(in >> extra);
  if (!parsed || b.x0 < 0 || b.y0 < 0 || b.x1 > width || b.y1 > height || b.x0 >= b.x1 || b.y0 >= b.y1)
    throw GlowError(option + ": expected X0,Y0,X1,Y1 with 0 <= X0 < X1 <= " + std::to_string(width) +
                    " and 0 <= Y0 < Y1 <= " + std::to_string(height) + " (pixels [X0, X1) x [Y0, Y1) of the " +
                    std::to_string(width) + "x" + std::to_string(height) + " frame), got \"" + text + "\"");
  return b;
}

}  // namespace glow
