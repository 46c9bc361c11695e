#include "viewport/viewport.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>

#include "core/colormap.h"
#include "render/camera.h"
#include "render/film_projection.h"
#include "scene/camera_moves.h"

namespace glow::ui {

namespace {

uint8_t byte(double display) { return static_cast<uint8_t>(std::lround(255.0 * std::clamp(display, 0.0, 1.0))); }

}  // namespace

Viewport::Viewport() = default;
Viewport::~Viewport() = default;

void Viewport::upload(EditorContext& ctx) {
  const auto frame = ctx.session->latestFrame();
  const auto sharpness = ctx.display.buffer == DisplayBuffer::Sharpness ? ctx.session->latestSharpnessView() : nullptr;
  // The document's exposure, not the frame's: exposure is display-only, so it shows this frame.
  const double exposure = exposureScale(ctx.document.scene().camera);
  frame_ = frame;  // a frame published again under a newer generation shares its buffers
  const void* film = frame ? frame->film.get() : nullptr;
  const void* denoised = frame ? frame->denoised.get() : nullptr;
  const bool liveChanged = !(film == shownFilm_ && denoised == shownDenoised_ && sharpness.get() == shownSharpness_ &&
                             ctx.display.buffer == shownBuffer_ && ctx.display.display == shownDisplay_ &&
                             ctx.display.view == shownView_ && exposure == shownExposure_);
  if (liveChanged) {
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
    liveRgba_ = std::move(rgba);
    ++liveVersion_;
    // What a snapshot keeps: the live image as shown.
    DisplayImage& shown = ctx.shownImage;
    shown = {width, height, std::vector<unsigned char>(static_cast<size_t>(width) * height * 3), {}};
    for (size_t i = 0; i < static_cast<size_t>(width) * height; ++i)
      for (int k = 0; k < 3; ++k) shown.rgb[3 * i + k] = liveRgba_[4 * i + k];
    ctx.shownSamples = frame && ctx.display.buffer != DisplayBuffer::Sharpness ? frame->samplesPerPixel : 0;
    shownFilm_ = film;
    shownDenoised_ = denoised;
    shownSharpness_ = sharpness.get();
    shownBuffer_ = ctx.display.buffer;
    shownDisplay_ = ctx.display.display;
    shownView_ = ctx.display.view;
    shownExposure_ = exposure;
  }
  if (ctx.snapshots.compare.mode != SnapshotCompare::Mode::Off && !ctx.snapshots.empty()) {
    uploadCompare(ctx);
  } else if (liveChanged || !compareKey_.empty()) {
    texture_.upload(ctx.shownImage.width, ctx.shownImage.height, liveRgba_.data());
    compareKey_.clear();
    compareError_.clear();
  }
}

// The comparison, recomposed when its inputs change (a divider drag, a new live pass).
void Viewport::uploadCompare(EditorContext& ctx) {
  const SnapshotCompare& c = ctx.snapshots.compare;
  const auto& list = ctx.snapshots.list();
  auto idOf = [&](int i) { return i >= 0 && i < int(list.size()) ? std::to_string(list[i].id) : "live" + std::to_string(liveVersion_); };
  const std::string key = std::to_string(int(c.mode)) + "|" + idOf(c.a) + "|" + idOf(c.b) + "|" + std::to_string(c.divider) +
                          "|" + std::to_string(c.gain);
  if (key == compareKey_) return;
  compareKey_ = key;
  try {
    const DisplayImage image = ctx.snapshots.compareImage(ctx.shownImage);
    texture_.upload(image);
    compareError_.clear();
  } catch (const GlowError& e) {
    compareError_ = e.what();
    texture_.upload(ctx.shownImage.width, ctx.shownImage.height, liveRgba_.data());
  }
}

void Viewport::draw(EditorContext& ctx, const WindowLayout& layout) {
  const double now = glfwGetTime();
  ctx.session->setSettings([&] {
    LiveSettings s = ctx.liveSettings;
    s.sharpnessView = ctx.display.buffer == DisplayBuffer::Sharpness;
    s.featureView = ctx.display.buffer == DisplayBuffer::Albedo || ctx.display.buffer == DisplayBuffer::Normal ||
                    ctx.display.buffer == DisplayBuffer::Depth;
    s.paused = ctx.drag.holdRenderer(now);  // the proxy has the cores while the view moves
    return s;
  }());
  upload(ctx);
  const ImVec2 pos(layout.leftWidth, layout.menuHeight);
  const ImVec2 full(layout.width - layout.leftWidth - layout.rightWidth, layout.height - layout.menuHeight - layout.statusHeight);
  // The snapshot strip takes the bottom of the viewport once there is a snapshot.
  const float stripHeight = ctx.snapshots.empty() ? 0.0f : 112.0f;
  const ImVec2 size(full.x, full.y - stripHeight);
  ImGui::SetNextWindowPos(pos);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::SetNextWindowSize(full);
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
  // proxy of the scene as it is now; otherwise the newest traced pass (or the A/B comparison).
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
  if (!proxyShown_ && !texture_.empty()) draw->AddImage(texture_.imguiId(), imageMin, imageMax);
  ImGui::SetCursorScreenPos(imageMin);
  ImGui::InvisibleButton("##image", imageSize, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle |
                                                   ImGuiButtonFlags_MouseButtonRight);
  const bool comparing = ctx.snapshots.compare.mode != SnapshotCompare::Mode::Off && !ctx.snapshots.empty();
  if (comparing && !proxyShown_) drawCompareOverlays(ctx, imageMin, imageSize);
  else drawOverlays(ctx, imageMin, imageSize);
  handleInput(ctx, imageMin, imageSize, now);
  // The snapshot button, top right (K).
  ImGui::SetCursorScreenPos(ImVec2(pos.x + size.x - 118, pos.y + 6));
  if (ImGui::Button("Snapshot (K)")) takeSnapshot(ctx);
  if (stripHeight > 0.0f) drawSnapshotStrip(ctx, ImVec2(pos.x, pos.y + size.y), ImVec2(full.x, stripHeight));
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
  // While comparing as a split, the left button drags the divider (a wipe, as in RV or Nuke).
  SnapshotCompare& compare = ctx.snapshots.compare;
  const bool splitting = compare.mode == SnapshotCompare::Mode::Split && !ctx.snapshots.empty();
  if (splitting && ImGui::IsItemActive() && ImGui::IsMouseDown(0) && !io.KeyAlt) {
    compare.divider = std::clamp(double((io.MousePos.x - imageMin.x) / imageSize.x), 0.0, 1.0);
    return;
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
    if (hovered && !splitting && ImGui::IsMouseReleased(0) && !io.KeyAlt && ImGui::GetMouseDragDelta(0).x == 0 &&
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
    if (ImGui::IsKeyPressed(GLFW_KEY_K, false) && !io.KeyCtrl) takeSnapshot(ctx);
  }
  commitWorkingScene(ctx, working, changed);
}

void Viewport::drawCompareOverlays(EditorContext& ctx, const ImVec2& imageMin, const ImVec2& imageSize) {
  const Snapshots& snapshots = ctx.snapshots;
  const SnapshotCompare& c = snapshots.compare;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 imageMax(imageMin.x + imageSize.x, imageMin.y + imageSize.y);
  auto label = [&](const ImVec2& at, const std::string& text) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2), IM_COL32(0, 0, 0, 170), 3.0f);
    draw->AddText(at, IM_COL32(255, 255, 255, 235), text.c_str());
  };
  const std::string a = "A: " + snapshots.sideLabel(c.a), b = "B: " + snapshots.sideLabel(c.b);
  if (!compareError_.empty()) {
    label(ImVec2(imageMin.x + 10, imageMin.y + 10), compareError_);
    return;
  }
  if (c.mode == SnapshotCompare::Mode::Split) {
    const float x = imageMin.x + float(c.divider) * imageSize.x;
    draw->AddLine(ImVec2(x, imageMin.y), ImVec2(x, imageMax.y), IM_COL32(255, 255, 255, 220), 2.0f);
    draw->AddCircleFilled(ImVec2(x, imageMin.y + imageSize.y * 0.5f), 7.0f, IM_COL32(255, 255, 255, 230));
    label(ImVec2(imageMin.x + 10, imageMin.y + 10), a);
    label(ImVec2(imageMax.x - 10 - ImGui::CalcTextSize(b.c_str()).x, imageMin.y + 10), b);
    return;
  }
  // Difference: the legend's viridis scale from 0 to 1/gain of full scale.
  label(ImVec2(imageMin.x + 10, imageMin.y + 10), "|A - B|   " + a + "   " + b);
  const float barWidth = 220, barHeight = 12;
  const ImVec2 bar(imageMax.x - barWidth - 16, imageMax.y - 40);
  draw->AddRectFilled(ImVec2(bar.x - 8, bar.y - 22), ImVec2(bar.x + barWidth + 8, bar.y + barHeight + 22), IM_COL32(0, 0, 0, 170), 3.0f);
  for (int i = 0; i < int(barWidth); ++i) {
    const Vec3 v = viridis(i / (barWidth - 1));
    draw->AddRectFilled(ImVec2(bar.x + i, bar.y), ImVec2(bar.x + i + 1, bar.y + barHeight),
                        IM_COL32(int(255 * v.x), int(255 * v.y), int(255 * v.z), 255));
  }
  char top[64];
  std::snprintf(top, sizeof top, "%.1f%%", 100.0 / c.gain);
  draw->AddText(ImVec2(bar.x, bar.y + barHeight + 3), IM_COL32(255, 255, 255, 220), "0");
  draw->AddText(ImVec2(bar.x + barWidth - ImGui::CalcTextSize(top).x, bar.y + barHeight + 3), IM_COL32(255, 255, 255, 220), top);
  char title[64];
  std::snprintf(title, sizeof title, "largest channel difference, gain x%g", c.gain);
  draw->AddText(ImVec2(bar.x, bar.y - 18), IM_COL32(255, 255, 255, 220), title);
}

void Viewport::drawSnapshotStrip(EditorContext& ctx, const ImVec2& pos, const ImVec2& size) {
  Snapshots& snapshots = ctx.snapshots;
  SnapshotCompare& c = snapshots.compare;
  ImGui::SetCursorScreenPos(pos);
  ImGui::BeginChild("snapshot strip", size, false, ImGuiWindowFlags_HorizontalScrollbar);
  // Thumbnails by snapshot id; drop those of deleted snapshots.
  std::erase_if(thumbnails_, [&](const auto& t) {
    return std::none_of(snapshots.list().begin(), snapshots.list().end(), [&](const Snapshot& s) { return s.id == t.first; });
  });
  ImGui::BeginGroup();
  int mode = static_cast<int>(c.mode);
  ImGui::TextDisabled("Compare");
  ImGui::RadioButton("Off", &mode, 0);
  ImGui::RadioButton("Split", &mode, 1);
  ImGui::RadioButton("Difference", &mode, 2);
  c.mode = SnapshotCompare::Mode(mode);
  ImGui::EndGroup();
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::TextDisabled("A: %s", snapshots.sideLabel(c.a).c_str());
  ImGui::TextDisabled("B: %s", snapshots.sideLabel(c.b).c_str());
  if (c.mode == SnapshotCompare::Mode::Difference) {
    float gain = float(c.gain);
    ImGui::SetNextItemWidth(120);
    if (ImGui::SliderFloat("gain", &gain, 1.0f, 64.0f, "x%.1f", ImGuiSliderFlags_Logarithmic)) c.gain = gain;
  } else if (c.mode == SnapshotCompare::Mode::Split) {
    float divider = float(c.divider);
    ImGui::SetNextItemWidth(120);
    if (ImGui::SliderFloat("divider", &divider, 0.0f, 1.0f, "%.2f")) c.divider = divider;
  }
  ImGui::BeginDisabled(c.a < 0);
  if (ImGui::SmallButton("Restore A")) restoreSnapshot(ctx, size_t(c.a));
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Put snapshot A's preset back as the scene (one undoable edit)");
  ImGui::SameLine();
  if (ImGui::SmallButton("Delete A")) snapshots.remove(size_t(c.a));
  ImGui::EndDisabled();
  ImGui::EndGroup();
  const float thumbHeight = size.y - 34;
  for (size_t i = 0; i < snapshots.list().size(); ++i) {
    const Snapshot& s = snapshots.list()[i];
    auto t = std::find_if(thumbnails_.begin(), thumbnails_.end(), [&](const auto& x) { return x.first == s.id; });
    if (t == thumbnails_.end()) {
      thumbnails_.emplace_back(s.id, GlTexture{});
      thumbnails_.back().second.upload(s.image);
      t = thumbnails_.end() - 1;
    }
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::PushID(static_cast<int>(s.id));
    const float w = thumbHeight * float(s.image.width) / float(std::max(1, s.image.height));
    const bool isA = c.a == int(i), isB = c.b == int(i);
    ImGui::PushStyleColor(ImGuiCol_Button, isA ? ImVec4(0.95f, 0.55f, 0.25f, 1) : isB ? ImVec4(0.3f, 0.6f, 1.0f, 1)
                                                                                     : ImVec4(0.2f, 0.2f, 0.22f, 1));
    if (ImGui::ImageButton(t->second.imguiId(), ImVec2(w, thumbHeight), ImVec2(0, 0), ImVec2(1, 1), 2)) {
      c.a = int(i);
      if (c.mode == SnapshotCompare::Mode::Off) c.mode = SnapshotCompare::Mode::Split;
    }
    ImGui::PopStyleColor();
    if (ImGui::IsItemClicked(1)) c.b = int(i);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s, %d spp\nleft click: A, right click: B (B is the live viewport until chosen)", s.label.c_str(),
                        s.samplesPerPixel);
    ImGui::TextUnformatted(s.label.c_str());
    ImGui::PopID();
    ImGui::EndGroup();
  }
  ImGui::EndChild();
}

}  // namespace glow::ui
