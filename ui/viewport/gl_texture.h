#pragma once
// An OpenGL texture holding one 8-bit image (the viewport, snapshot thumbnails, the contact
// sheet), for ImGui::Image. Made and used on the UI thread only.
#include <cstdint>
#include <vector>

#include <imgui.h>

#include "render/image_output.h"

namespace glow::ui {

class GlTexture {
 public:
  GlTexture() = default;
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;
  GlTexture(GlTexture&& other) noexcept;
  GlTexture& operator=(GlTexture&& other) noexcept;

  void upload(int width, int height, const uint8_t* rgba);  // RGBA8, rows from the top
  void upload(const DisplayImage& image);                    // RGB8
  bool empty() const { return id_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  ImTextureID imguiId() const { return reinterpret_cast<ImTextureID>(static_cast<intptr_t>(id_)); }

 private:
  unsigned id_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace glow::ui
