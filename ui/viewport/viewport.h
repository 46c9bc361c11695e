#pragma once
// The viewport: the newest pass of the progressive render as a texture, the display buffers,
// the strand overlay, and the mouse and keys of a 3D tool (orbit, pan, zoom, frame, pick, and
// Blender's G / R / S to move, turn and scale the selected mesh). While the camera or a mesh is
// dragged it shows the rasterised proxy (viewport/proxy_view.h) and holds the path tracer,
// which restarts from its pixel-size preview when the drag pauses (viewport/drag_pacer.h).
#include <cstdint>
#include <memory>
#include <vector>

#include <imgui.h>

#include "editor/editor_context.h"
#include "panels/panels.h"
#include "viewport/display_image.h"
#include "viewport/gl_texture.h"
#include "viewport/proxy_view.h"

namespace glow::ui {

class Viewport {
 public:
  Viewport();
  ~Viewport();
  void draw(EditorContext& ctx, const WindowLayout& layout);

 private:
  void upload(EditorContext& ctx);
  void uploadCompare(EditorContext& ctx);
  void handleInput(EditorContext& ctx, const ImVec2& imageMin, const ImVec2& imageSize, double now);
  void drawOverlays(EditorContext& ctx, const ImVec2& imageMin, const ImVec2& imageSize);
  void drawCompareOverlays(EditorContext& ctx, const ImVec2& imageMin, const ImVec2& imageSize);
  // The snapshot strip along the bottom: thumbnails (left click: A, right click: B), the compare
  // mode, Restore and Delete.
  void drawSnapshotStrip(EditorContext& ctx, const ImVec2& pos, const ImVec2& size);

  GlTexture texture_;        // what the viewport shows: the live image or the comparison
  std::vector<uint8_t> liveRgba_;
  uint64_t liveVersion_ = 0;  // bumped whenever liveRgba_ changes
  std::string compareKey_;    // the comparison in texture_ ("" when it shows the live image)
  std::string compareError_;
  std::vector<std::pair<uint64_t, GlTexture>> thumbnails_;  // by snapshot id
  // What the texture shows, to upload only when it changes.
  const void* shownFilm_ = nullptr;
  const void* shownDenoised_ = nullptr;
  const void* shownSharpness_ = nullptr;
  DisplayBuffer shownBuffer_ = DisplayBuffer::Beauty;
  std::string shownDisplay_, shownView_;
  double shownExposure_ = 0.0;
  std::shared_ptr<const LiveFrame> frame_;  // the frame on screen (kept alive)
  ProxyView proxy_;
  bool proxyShown_ = false;
  bool proxyFailed_ = false;  // the OpenGL proxy could not be built: drags show traced passes
  bool buttonDrag_ = false;  // the camera is being moved with a mouse button held

  // Modal transform of the selected mesh (G, R, S), started at `startMouse`.
  struct TransformDrag {
    char mode = 0;  // 'G', 'R', 'S' or 0
    ImVec2 startMouse;
    Scene before;
    bool scripted = false;           // started by the script's drag_mesh
    ImVec2 scriptedOffset{0, 0};     // the script's mouse motion so far
  } transform_;
};

}  // namespace glow::ui
