#include "viewport/viewport.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

#include "render/camera.h"
#include "render/film_projection.h"
#include "scene/camera_moves.h"

namespace glow::ui {

namespace {

uint8_t byte(double display) { return static_cast<uint8_t>(std::lround(255.0 * std::clamp(display, 0.0, 1.0))); }

}  // namespace

Viewport::Viewport() = default;
Viewport::~Viewport() {
  if (texture_) glDeleteTextures(1, &texture_);
}

void Viewport::upload(EditorContext& ctx) {
  const auto frame = ctx.session->latestFrame();
  const auto sharpness = ctx.display.buffer == DisplayBuffer::Sharpness ? ctx.session->latestSharpnessView() : nullptr;
  // The document's exposure, not the frame's: exposure is display-only, so it shows this frame.
  const double exposure = exposureScale(ctx.document.scene().camera);
  frame_ = frame;  // a frame published again under a newer generation shares its buffers
  const void* film = frame ? frame->film.get() : nullptr;
  const void* denoised = frame ? frame->denoised.get() : nullptr;
  if (film == shownFilm_ && denoised == shownDenoised_ && sharpness.get() == shownSharpness_ &&
      ctx.display.buffer == shownBuffer_ && ctx.display.display == shownDisplay_ && ctx.display.view == shownView_ &&
      exposure == shownExposure_)
    return;
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  if (ctx.display.buffer == DisplayBuffer::Sharpness) {
    if (!sharpness) return;
    width = sharpness->width;
    height = sharpness->height;
    rgba.assign(static_cast<size_t>(width) * height * 4, 255);
    for (size_t i = 0; i < static_cast<size_t>(width) * height; ++i)
      for (int k = 0; k < 3; ++k) rgba[4 * i + k] = byte(sharpness->rgb[3 * i + k]);
  } else {
    if (!frame) return;
    width = frame->film->width;
    height = frame->film->height;
    DisplayTransform display;
    try {
      display = ColourConfig::active()->displayTransform(ctx.display.display, ctx.display.view);
    } catch (const std::exception& e) {  // a view the config does not have: back to its default
      ctx.reportError(e.what());
      ctx.display.display.clear();
      ctx.display.view.clear();
      display = ColourConfig::active()->displayTransform("", "");
    }
    rgba = displayPixels(*frame, ctx.display.buffer, display, exposure);
  }
  if (!texture_) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  textureWidth_ = width;
  textureHeight_ = height;
  shownFilm_ = film;
  shownDenoised_ = denoised;
  shownSharpness_ = sharpness.get();
  shownBuffer_ = ctx.display.buffer;
  shownDisplay_ = ctx.display.display;
  shownView_ = ctx.display.view;
  shownExposure_ = exposure;
}

void Viewport::draw(EditorContext& ctx, const WindowLayout& layout) {
  const double now = glfwGetTime();
  ctx.session->setSettings([&] {
    LiveSettings s = ctx.liveSettings;
    s.sharpnessView = ctx.display.buffer == DisplayBuffer::Sharpness;
    s.paused = ctx.drag.holdRenderer(now);  // the proxy has the cores while the view moves
    return s;
  }());
  upload(ctx);
  const ImVec2 pos(layout.leftWidth, layout.menuHeight);
  const ImVec2 size(layout.width - layout.leftWidth - layout.rightWidth, layout.height - layout.menuHeight - layout.statusHeight);
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("Viewport", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBringToFrontOnFocus |
                   ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::PopStyleVar();
  // Fit the film's aspect into the region, letterboxed.
  const Scene& scene = ctx.document.scene();
  const double aspect = double(scene.render.width) / double(scene.render.height);
  ImVec2 imageSize = size;
  if (size.x / size.y > aspect) imageSize.x = static_cast<float>(size.y * aspect);
  else imageSize.y = static_cast<float>(size.x / aspect);
  const ImVec2 imageMin(pos.x + 0.5f * (size.x - imageSize.x), pos.y + 0.5f * (size.y - imageSize.y));
  const ImVec2 imageMax(imageMin.x + imageSize.x, imageMin.y + imageSize.y);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(pos, ImVec2(pos.x + size.x, pos.y + size.y), IM_COL32(18, 18, 20, 255));

  // While the view moves (and until the renderer has shown where it moved to), the rasterised
  // proxy of the scene as it is now; otherwise the newest traced pass.
  const auto stages = ctx.session->latestStages();
  proxyShown_ = !proxyFailed_ && stages && ctx.display.buffer != DisplayBuffer::Sharpness &&
                ctx.drag.showProxy(now, frame_ ? frame_->generation : 0);
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  try {
    if (!proxyFailed_ && stages && !proxyShown_) proxy_.prepare(*stages);
    if (proxyShown_) {
      const unsigned texture = proxy_.draw(scene, *stages, int(imageSize.x * scale.x), int(imageSize.y * scale.y));
      ctx.proxyFrameMs.push_back(proxy_.lastDrawMs());
      ctx.proxyCpuMs.push_back(proxy_.lastCpuMs());
      // OpenGL's rows start at the bottom.
      draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)), imageMin, imageMax, ImVec2(0, 1),
                     ImVec2(1, 0));
    }
  } catch (const std::exception& e) {
    // Without a proxy the viewport still works: it shows the traced passes during drags too.
    ctx.reportError(std::string("viewport proxy disabled: ") + e.what());
    proxyFailed_ = true;
    proxyShown_ = false;
  }
  ctx.proxyShownLastFrame = proxyShown_;
  if (!proxyShown_ && texture_)
    draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_)), imageMin, imageMax);
  ImGui::SetCursorScreenPos(imageMin);
  ImGui::InvisibleButton("##image", imageSize, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle |
                                                   ImGuiButtonFlags_MouseButtonRight);
  drawOverlays(ctx, imageMin, imageSize);
  handleInput(ctx, imageMin, imageSize, now);
  ImGui::End();
}

void Viewport::drawOverlays(EditorContext& ctx, const ImVec2& imageMin, const ImVec2& imageSize) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect(imageMin, ImVec2(imageMin.x + imageSize.x, imageMin.y + imageSize.y), true);
  // The overlay follows the scene of the image on screen, so the two never slide apart; the
  // proxy draws its own strands.
  const auto stages = frame_ ? frame_->stages : nullptr;
  if (stages && !proxyShown_) {
    const Scene& scene = stages->scene;
    const Camera camera = makeCamera(scene.camera, int(scene.render.width), int(scene.render.height));
    auto toScreen = [&](const Vec3& p) -> std::optional<ImVec2> {
      const auto f = projectToFilm(camera, p);
      if (!f) return std::nullopt;
      return ImVec2(imageMin.x + float(f->film.x) * imageSize.x, imageMin.y + float(f->film.y) * imageSize.y);
    };
    const auto& strands = stages->strands->strands;
    const size_t shown = std::min<size_t>(strands.size(), 4000);  // enough to read the shape
    if (ctx.display.showStrands) {
      for (size_t i = 0; i < shown; ++i) {
        const bool selected = (strands[i].mesh >= 0 && ctx.selection.kind == Selection::Kind::Mesh &&
                               size_t(strands[i].mesh) == ctx.selection.index) ||
                              (strands[i].explicit_index >= 0 && ctx.selection.kind == Selection::Kind::Strand &&
                               size_t(strands[i].explicit_index) == ctx.selection.index);
        const ImU32 colour = selected ? IM_COL32(255, 190, 90, 200) : IM_COL32(120, 200, 255, 110);
        std::optional<ImVec2> prev;
        for (int k = 0; k <= 8; ++k) {
          const auto p = toScreen(strands[i].curve.position(k / 8.0));
          if (p && prev) draw->AddLine(*prev, *p, colour, 1.0f);
          prev = p;
        }
      }
    }
    if (ctx.display.showRoots && (ctx.display.buffer == DisplayBuffer::Sharpness || ctx.display.showStrands))
      for (size_t i = 0; i < shown; ++i)
        if (strands[i].mesh >= 0)
          if (const auto p = toScreen(strands[i].curve.p[0])) draw->AddCircleFilled(*p, 1.8f, IM_COL32(255, 255, 255, 220));
  }
  if (transform_.mode) {
    const char* what = transform_.mode == 'G' ? "Move" : transform_.mode == 'R' ? "Rotate about Y" : "Scale";
    draw->AddText(ImVec2(imageMin.x + 10, imageMin.y + 10), IM_COL32(255, 255, 255, 230), what);
  }
  if (proxyShown_)
    draw->AddText(ImVec2(imageMin.x + 10, imageMin.y + imageSize.y - 24), IM_COL32(255, 255, 255, 160),
                  "proxy (path tracing resumes when the view stops)");
  draw->PopClipRect();
}

void Viewport::handleInput(EditorContext& ctx, const ImVec2& imageMin, const ImVec2& imageSize, double now) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  Scene working = ctx.document.scene();
  bool changed = false;
  const double perPixel = 1.0 / std::max(1.0f, imageSize.y);

  // Modal transform of the selected mesh (Blender's G, R, S): the mouse moves, LMB or Enter
  // confirms, RMB or Esc restores.
  const bool meshSelected = ctx.selection.kind == Selection::Kind::Mesh && ctx.selection.index < working.meshes.size();
  // The script's gizmo (drag_mesh) starts like its key and moves the mouse by a fixed step a
  // frame; its release confirms, like a left click.
  EditorContext::ScriptedDrag& scripted = ctx.scriptedDrag;
  if (!transform_.mode && scripted.gizmo && meshSelected) transform_ = {scripted.gizmo, io.MousePos, working, true};
  if (transform_.mode) {
    SceneMesh& mesh = working.meshes[ctx.selection.index];
    const SceneMesh& start = transform_.before.meshes[ctx.selection.index];
    if (transform_.scripted && scripted.frames > 0) {
      transform_.scriptedOffset.x += scripted.dx;
      transform_.scriptedOffset.y += scripted.dy;
      --scripted.frames;
    }
    const ImVec2 d(io.MousePos.x - transform_.startMouse.x + transform_.scriptedOffset.x,
                   io.MousePos.y - transform_.startMouse.y + transform_.scriptedOffset.y);
    const CameraSettings& cam = working.camera;
    const Vec3 forward = glm::normalize(cam.target - cam.position);
    const Vec3 right = glm::normalize(glm::cross(forward, cam.up));
    const Vec3 up = glm::cross(right, forward);
    const double distance = glm::length(start.transform.translate - cam.position);
    const double worldPerPixel = 2.0 * std::tan(glm::radians(cam.fov_deg) / 2) * distance * perPixel;
    mesh.transform = start.transform;
    if (transform_.mode == 'G') mesh.transform.translate += worldPerPixel * (double(d.x) * right - double(d.y) * up);
    if (transform_.mode == 'R') mesh.transform.rotate_deg.y += 0.5 * d.x;
    if (transform_.mode == 'S') mesh.transform.scale *= std::exp(0.01 * d.x);
    if (!(mesh.transform == ctx.document.scene().meshes[ctx.selection.index].transform)) {
      ctx.document.edit(working);
      ctx.drag.moved(now);
    }
    const bool scriptReleased = transform_.scripted && !scripted.held;
    if (ImGui::IsMouseClicked(0) || ImGui::IsKeyPressed(GLFW_KEY_ENTER) || scriptReleased) {
      transform_.mode = 0;
      ctx.document.commitEdit();
      ctx.drag.released();
    } else if (ImGui::IsMouseClicked(1) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
      transform_.mode = 0;
      ctx.document.edit(transform_.before);
      ctx.document.commitEdit();
      ctx.drag.released();
    }
    return;
  }
  if (hovered && !io.WantTextInput && meshSelected && !io.KeyCtrl) {
    for (char key : {'G', 'R', 'S'})
      if (ImGui::IsKeyPressed(key, false)) transform_ = {key, io.MousePos, working};
  }

  // The script's orbit goes through the same handling as the mouse's (middle-button orbit).
  const bool scriptedMove = scripted.frames > 0 && !scripted.gizmo;
  ImVec2 delta = io.MouseDelta;
  if (scriptedMove) {
    delta = ImVec2(scripted.dx, scripted.dy);
    --scripted.frames;
  }
  bool cameraMoved = false;
  if (hovered || scriptedMove) {
    // Orbit: middle drag (Blender) or Alt+left (Maya, Houdini); pan: Shift+middle or Alt+middle;
    // dolly: wheel or Alt+right.
    const bool middle = ImGui::IsMouseDown(2) || scriptedMove, left = ImGui::IsMouseDown(0), rightButton = ImGui::IsMouseDown(1);
    const bool moving = delta.x != 0.0f || delta.y != 0.0f;
    if (moving && ((middle && !io.KeyShift && !io.KeyAlt) || (left && io.KeyAlt))) {
      working.camera = orbitCamera(working.camera, -delta.x * 0.008, delta.y * 0.008);
      cameraMoved = true;
    } else if (moving && middle && (io.KeyShift || io.KeyAlt)) {
      working.camera = panCamera(working.camera, -delta.x * perPixel, delta.y * perPixel);
      cameraMoved = true;
    } else if (moving && rightButton && io.KeyAlt) {
      working.camera = dollyCamera(working.camera, std::exp(-0.01 * (delta.x + delta.y)));
      cameraMoved = true;
    }
    buttonDrag_ = buttonDrag_ || cameraMoved;
    if (hovered && io.MouseWheel != 0.0f) {
      working.camera = dollyCamera(working.camera, std::pow(0.9, io.MouseWheel));
      cameraMoved = true;
    }
    // Click to select what is under the cursor.
    if (hovered && ImGui::IsMouseReleased(0) && !io.KeyAlt && ImGui::GetMouseDragDelta(0).x == 0 &&
        ImGui::GetMouseDragDelta(0).y == 0) {
      if (const auto stages = ctx.session->latestStages()) {
        const Vec2 film((io.MousePos.x - imageMin.x) / imageSize.x, (io.MousePos.y - imageMin.y) / imageSize.y);
        const Camera camera = makeCamera(stages->scene.camera, int(stages->scene.render.width), int(stages->scene.render.height));
        const auto hit = stages->render->surfaces->intersect(generateRay(camera, film, Vec2(0.5)));
        ctx.selection = hit ? Selection{Selection::Kind::Mesh, hit->mesh} : Selection{};
      }
    }
  }
  if (cameraMoved) ctx.drag.moved(now);
  // A button drag ends with its button; wheel steps end by pausing (DragPacer::kPauseSeconds).
  const bool buttonHeld = ImGui::IsMouseDown(0) || ImGui::IsMouseDown(1) || ImGui::IsMouseDown(2) || scripted.held;
  if (buttonDrag_ && !buttonHeld) {
    buttonDrag_ = false;
    ctx.drag.released();
  }
  changed |= cameraMoved;
  if ((hovered || ImGui::IsWindowFocused()) && !io.WantTextInput) {
    // F frames the selection (numpad . in Blender), Home frames everything.
    const bool frameSelected = ImGui::IsKeyPressed(GLFW_KEY_F, false) || ImGui::IsKeyPressed(GLFW_KEY_KP_DECIMAL, false);
    const bool frameAll = ImGui::IsKeyPressed(GLFW_KEY_HOME, false);
    if ((frameSelected || frameAll) && ctx.session->latestStages()) {
      const auto stages = ctx.session->latestStages();
      Vec3 lo(kInfinity), hi(-kInfinity);
      for (size_t m = 0; m < working.meshes.size() && m < stages->geometry.meshes.size(); ++m) {
        if (frameSelected && !(meshSelected && m == ctx.selection.index)) continue;
        const Mat4 toWorld = working.meshes[m].transform.matrix();
        for (const Vec3& p : stages->geometry.meshes[m]->positions) {
          const Vec3 w = transformPoint(toWorld, p);
          lo = glm::min(lo, w);
          hi = glm::max(hi, w);
        }
      }
      if (lo.x <= hi.x) {
        working.camera = frameBounds(working.camera, lo, hi);
        changed = true;
      }
    }
    if (ImGui::IsKeyPressed(GLFW_KEY_O, false)) ctx.display.showStrands = !ctx.display.showStrands;
  }
  commitWorkingScene(ctx, working, changed);
}

}  // namespace glow::ui
