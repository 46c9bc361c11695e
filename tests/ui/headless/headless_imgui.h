#pragma once
// ImGui without a window or a renderer (the mock backend of the editor's UI tests): a context
// with a display size, a built font atlas and hand-set mouse state, so panels run frame by
// frame and their widgets are clicked where ImGui placed them. Nothing is drawn; Render() only
// builds the draw lists.
#include <imgui.h>
#include <imgui_internal.h>

#include <functional>

namespace glow::test {

class HeadlessImGui {
 public:
  HeadlessImGui() {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(1280, 720);
    io.DeltaTime = 1.0f / 60.0f;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the atlas, as a backend would
  }
  ~HeadlessImGui() { ImGui::DestroyContext(context_); }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;

  // One frame: `draw` between NewFrame and Render, with the mouse where it was left.
  void frame(const std::function<void()>& draw) {
    ImGui::NewFrame();
    draw();
    ImGui::Render();
  }

  // Moves the mouse to `at` and clicks `button` there: a frame to arrive, one pressed, one
  // released (ImGui opens context menus and activates menu items on release).
  void click(ImVec2 at, int button, const std::function<void()>& draw) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = at;
    frame(draw);
    io.MouseDown[button] = true;
    frame(draw);
    io.MouseDown[button] = false;
    frame(draw);
  }

  // The innermost open popup (a context menu) or nullptr.
  static ImGuiWindow* openPopup() {
    ImGuiContext& g = *ImGui::GetCurrentContext();
    return g.OpenPopupStack.empty() ? nullptr : g.OpenPopupStack.back().Window;
  }

 private:
  ImGuiContext* context_ = nullptr;
};

}  // namespace glow::test
