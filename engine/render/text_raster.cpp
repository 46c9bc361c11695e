#include "render/text_raster.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include "core/error.h"

namespace glow {

namespace {

constexpr const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<char32_t> codePoints(const std::string& text) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    const int length = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    if (length == 0 || i + length > text.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t c = length == 1 ? b : b & (0x7F >> length);
    for (int k = 1; k < length; ++k) c = (c << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
    out.push_back(c);
    i += length;
  }
  return out;
}

// The one FreeType face, opened on first use; FreeType faces are not thread-safe, so every use
// holds the lock.
class Font {
 public:
  static Font& instance() {
    static Font font;
    return font;
  }
  std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }

  // Glyph `c` rendered at `size` (FreeType's slot, valid until the next call).
  FT_GlyphSlot glyph(char32_t c, int size) {
    open();
    if (size != size_) {
      FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(size));
      size_ = size;
    }
    if (FT_Load_Char(face_, c, FT_LOAD_RENDER | FT_LOAD_NO_HINTING) != 0 &&
        FT_Load_Char(face_, '?', FT_LOAD_RENDER | FT_LOAD_NO_HINTING) != 0)
      throw GlowError("contact sheet: the font " + std::string(kFontPath) + " cannot draw U+" + std::to_string(c));
    return face_->glyph;
  }
  int ascent() const { return static_cast<int>(std::lround(face_->size->metrics.ascender / 64.0)); }

 private:
  Font() = default;
  ~Font() {
    if (face_) FT_Done_Face(face_);
    if (library_) FT_Done_FreeType(library_);
  }
  void open() {
    if (face_) return;
    if (!library_ && FT_Init_FreeType(&library_) != 0) throw GlowError("contact sheet: FreeType cannot start");
    if (FT_New_Face(library_, kFontPath, 0, &face_) != 0) {
      face_ = nullptr;
      throw GlowError(std::string("contact sheet: cannot load the font ") + kFontPath + "; install Debian's fonts-dejavu-core");
    }
  }
  std::mutex mutex_;
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  int size_ = 0;
};

int advance(FT_GlyphSlot g) { return static_cast<int>(g->advance.x >> 6); }

}  // namespace

int textWidth(const std::string& text, int pixelSize) {
  Font& font = Font::instance();
  auto held = font.lock();
  int width = 0;
  for (char32_t c : codePoints(text)) width += advance(font.glyph(c, pixelSize));
  return width;
}

void drawText(TextTarget target, const std::string& text, int x, int top, int pixelSize, const float colour[3],
              bool centred) {
  if (text.empty()) return;
  const int start = centred ? x - textWidth(text, pixelSize) / 2 : x;
  Font& font = Font::instance();
  auto held = font.lock();
  int penX = start;
  for (char32_t c : codePoints(text)) {
    const FT_GlyphSlot g = font.glyph(c, pixelSize);
    const FT_Bitmap& b = g->bitmap;
    const int baseline = top + font.ascent();
    for (unsigned row = 0; row < b.rows; ++row)
      for (unsigned column = 0; column < b.width; ++column) {
        const int px = penX + g->bitmap_left + static_cast<int>(column);
        const int py = baseline - g->bitmap_top + static_cast<int>(row);
        if (px < 0 || py < 0 || px >= target.width || py >= target.height) continue;
        const float coverage = b.buffer[static_cast<int>(row) * b.pitch + static_cast<int>(column)] / 255.0f;
        unsigned char* p = target.rgb + 3 * (static_cast<size_t>(py) * target.width + px);
        for (int k = 0; k < 3; ++k)
          p[k] = static_cast<unsigned char>(std::lround(p[k] * (1.0f - coverage) + 255.0f * colour[k] * coverage));
      }
    penX += advance(g);
  }
}

}  // namespace glow
