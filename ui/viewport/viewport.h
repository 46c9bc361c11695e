#pragma once
// The viewport: the newest pass of the progressive render as a texture, the display buffers,
// the strand overlay, and the mouse and keys of a 3D tool (orbit, pan, zoom, frame, pick, and
// Blender's G / R / S to move, turn and scale the selected mesh).
#include <cstdint>
#include <memory>
#include <vector>

#include <imgui.h>

#include "editor/editor_context.h"
#include "panels/panels.h"
#include "render/colour_config.h"

namespace glow::ui {

// Display-referred RGBA8 of one buffer of a frame (or the sharpness view), for the texture.
// The beauty goes through `display` (an OCIO display/view), the feature buffers through fixed maps.
std::vector<uint8_t> displayPixels(const LiveFrame& frame, DisplayBuffer buffer, const DisplayTransform& display,
                                   double exposure);

class Viewport {
 public:
  Viewport();
  ~Viewport();
  void draw(EditorContext& ctx, const WindowLayout& layout);

 private:
  void upload(EditorContext& ctx);
  void handleInput(EditorContext& ctx, const ImVec2& imageMin, const ImVec2& imageSize);
  void drawOverlays(EditorContext& ctx, const ImVec2& imageMin, const ImVec2& imageSize);

  unsigned texture_ = 0;
  int textureWidth_ = 0, textureHeight_ = 0;
  // What the texture shows, to upload only when it changes.
  const void* shownFrame_ = nullptr;
  const void* shownSharpness_ = nullptr;
  DisplayBuffer shownBuffer_ = DisplayBuffer::Beauty;
  std::string shownDisplay_, shownView_;
  double shownExposure_ = 0.0;
  std::shared_ptr<const LiveFrame> frame_;  // keeps the shown frame alive

  // Modal transform of the selected mesh (G, R, S), started at `startMouse`.
  struct TransformDrag {
    char mode = 0;  // 'G', 'R', 'S' or 0
    ImVec2 startMouse;
    Scene before;
  } drag_;
};

}  // namespace glow::ui
