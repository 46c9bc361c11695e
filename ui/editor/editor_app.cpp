#include "editor/editor_app.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "core/interrupt.h"
#include "core/resources.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "io/preset.h"
#include "render/image_output.h"
#include "panels/panels.h"
#include "panels/wedge_panel.h"
#include "render/colour_config.h"
#include "script/script_runner.h"
#include "viewport/viewport.h"

namespace glow::ui {

namespace {

std::vector<std::string> gDroppedPaths;  // filled by the GLFW drop callback, drained each frame

void onDrop(GLFWwindow*, int count, const char** paths) {
  for (int i = 0; i < count; ++i) gDroppedPaths.emplace_back(paths[i]);
}

void applyStyle() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0.0f;
  s.FrameRounding = 3.0f;
  s.GrabRounding = 3.0f;
  s.FramePadding = ImVec2(6, 3);
  s.ItemSpacing = ImVec2(8, 5);
  s.WindowBorderSize = 0.0f;
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.16f, 0.16f, 0.17f, 1.0f);
  c[ImGuiCol_MenuBarBg] = ImVec4(0.12f, 0.12f, 0.13f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.26f, 0.27f, 0.29f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.33f, 0.34f, 0.37f, 1.0f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.86f, 0.48f, 0.20f, 0.8f);
  c[ImGuiCol_FrameBg] = ImVec4(0.22f, 0.22f, 0.24f, 1.0f);
  c[ImGuiCol_SliderGrab] = ImVec4(0.95f, 0.55f, 0.25f, 1.0f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(1.0f, 0.65f, 0.3f, 1.0f);
  c[ImGuiCol_CheckMark] = ImVec4(1.0f, 0.6f, 0.3f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.28f, 0.28f, 0.31f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.36f, 0.36f, 0.40f, 1.0f);
  c[ImGuiCol_PlotHistogram] = ImVec4(0.95f, 0.55f, 0.25f, 1.0f);
}

void loadFont() {
  ImGuiIO& io = ImGui::GetIO();
  for (const char* path : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"})
    if (std::filesystem::exists(path) && io.Fonts->AddFontFromFileTTF(path, 15.0f)) return;
  io.Fonts->AddFontDefault();
}

// The window as drawn, read back and written as a PNG (scripted screenshots, "Export viewport").
void writeScreenshot(const std::string& path, int width, int height) {
  std::vector<uint8_t> rgb(static_cast<size_t>(width) * height * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  // OpenGL rows start at the bottom: flipped, then written like every PNG (render/image_output.h).
  const size_t row = static_cast<size_t>(width) * 3;
  std::vector<uint8_t> flipped(rgb.size());
  for (int y = 0; y < height; ++y) std::copy_n(&rgb[(height - 1 - y) * row], row, &flipped[y * row]);
  writePngBytes(path, width, height, flipped.data());
}

// The exception in flight, for the error popup.
std::string describeException() {
  try {
    throw;
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "an unknown exception";
  }
}

std::string windowTitle(const EditorContext& ctx) {
  const std::string name = ctx.document.path().empty() ? "untitled" : std::filesystem::path(ctx.document.path()).filename().string();
  return "Glow - " + name + (ctx.document.dirty() ? " *" : "");
}

// Hands the document's scene to the worker when its revision changed (and the view is not
// being dragged: the proxy shows that); undoes an edit the worker could not build (an unusable
// value the preset reader cannot catch), so the scene stays as it was, and says why.
void syncSession(EditorContext& ctx, uint64_t& handledError) {
  if (!ctx.drag.holdRenderer(glfwGetTime())) {
    if (ctx.document.revision() != ctx.submittedRevision) {
      ctx.submittedRevision = ctx.document.revision();
      ctx.submittedGeneration = ctx.session->submit(ctx.document.scene());
    }
    // A drag that ended where it began (Esc) submits nothing: the generation on screen is its.
    ctx.drag.submitted(ctx.submittedGeneration);
  }
  const LiveStatus status = ctx.session->status();
  if (!status.error.empty() && status.errorGeneration == ctx.submittedGeneration && handledError != status.errorGeneration) {
    handledError = status.errorGeneration;
    ctx.reportError(status.error);
    ctx.document.commitEdit();
    if (ctx.document.canUndo()) ctx.document.undo();
  }
}

}  // namespace

int runEditor(const EditorOptions& options) {
  installInterruptHandlers();
  // Everything that can fail before a window exists fails here, on the command line.
  LoadedScene loaded;
  try {
    const std::string presetPath = options.preset.empty() ? resourcePath("default.json") : options.preset;
    loaded = loadScene(presetPath);
    // $OCIO's config and its default display/view: the panels and the viewport use them every frame.
    ColourConfig::active()->displayTransform("", "");
  } catch (const std::exception& e) {
    std::cerr << "glow-editor: error: " << e.what() << "\n";
    return 1;
  }
  std::optional<ScriptRunner> script;
  if (!options.script.empty()) {
    try {
      script = ScriptRunner::load(options.script);
    } catch (const std::exception& e) {
      std::cerr << "glow-editor: error: " << e.what() << "\n";
      return 1;
    }
  }

  if (!glfwInit()) {
    std::cerr << "glow-editor: error: cannot initialise GLFW (no display? headless use: glow render)\n";
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, "Glow", nullptr, nullptr);
  if (!window) {
    std::cerr << "glow-editor: error: cannot create an OpenGL 3.3 core window\n";
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  glfwSetDropCallback(window, onDrop);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is fixed; nothing to remember
  applyStyle();
  loadFont();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  int exitCode = 0;
  {
    LiveSession session;
    RecoverySession recovery;
    EditorContext ctx;
    ctx.window = window;
    ctx.session = &session;
    ctx.recovery = &recovery;
    if (!options.ignoreRecovery) ctx.recoveryOffer = recovery.leftOver();
    if (!recovery.error().empty()) ctx.lastMessage = recovery.error();
    ctx.recent = RecentFiles::load();
    ctx.scriptMode = script.has_value();
    ctx.document.reset(loaded.scene, options.preset);
    if (!options.preset.empty()) {
      ctx.recent.add("presets", options.preset);
      ctx.recent.save();
    }
    Viewport viewport;
    WedgeWindows wedgeWindows;
    uint64_t handledError = 0;
    std::string lastTitle;

    while (!ctx.quitRequested && !interruptRequested()) {
      glfwWaitEventsTimeout(1.0 / 60.0);
      const auto frameStart = std::chrono::steady_clock::now();
      if (glfwWindowShouldClose(window)) {
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        requestQuit(ctx);
      }
      for (const std::string& path : gDroppedPaths) {
        if (std::filesystem::path(path).extension() == ".json") openPreset(ctx, path);
        else addMeshFile(ctx, path);
      }
      gDroppedPaths.clear();
      finishMeshImports(ctx);
      ctx.drag.nextFrame();

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      int width = 0, height = 0;
      glfwGetFramebufferSize(window, &width, &height);
      WindowLayout layout;
      layout.width = float(width);
      layout.height = float(height);
      layout.menuHeight = ImGui::GetFrameHeight();
      layout.statusHeight = ImGui::GetFrameHeight() + 8;
      layout.leftWidth = 240;
      layout.rightWidth = 380;

      // The frame's UI work under a guard (issue 16): an exception from a panel, a dialog or the
      // script is shown in the error popup and the scene is kept; ImGui's window stack is
      // unwound so the next frame starts clean.
      std::string screenshot;
      try {
        drawMenuBar(ctx);
        drawOutliner(ctx, layout);
        drawProperties(ctx, layout);
        viewport.draw(ctx, layout);
        wedgeWindows.draw(ctx);
        drawStatusBar(ctx, layout);
        drawDialogs(ctx);
        handleShortcuts(ctx);
        if (script) {
          script->step(ctx, screenshot);
          if (script->finished()) {
            exitCode = script->exitCode();
            ctx.quitRequested = true;
          }
        }
        syncSession(ctx, handledError);
        if (glfwGetTime() - ctx.lastAutosave >= ctx.autosaveSeconds) {
          ctx.autosave();
          ctx.lastAutosave = glfwGetTime();
        }
      } catch (...) {
        ImGui::ErrorCheckEndFrameRecover(nullptr);
        if (ctx.document.editing()) ctx.document.commitEdit();
        ctx.reportError("Internal error (the scene was kept): " + describeException());
      }
      const std::string title = windowTitle(ctx);
      if (title != lastTitle) glfwSetWindowTitle(window, (lastTitle = title).c_str());

      ImGui::Render();
      glViewport(0, 0, width, height);
      glClearColor(0.1f, 0.1f, 0.11f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      // The UI thread's own work this frame (the scripted screenshot below is the script's).
      ctx.frameTimesMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frameStart).count());
      if (!ctx.pngExportPath.empty()) std::swap(screenshot, ctx.pngExportPath);
      if (!screenshot.empty()) {
        try {
          writeScreenshot(screenshot, width, height);
        } catch (const std::exception& e) {
          ctx.reportError(e.what());
        }
        ctx.pngExportPath.clear();
      }
      glfwSwapBuffers(window);
    }
    ctx.exportJob.cancel();
    ctx.wedgeJob.cancel();
    if (interruptRequested()) {
      // SIGINT/SIGTERM (a logout, a farm's kill): the unsaved changes go to the recovery file
      // and are offered at the next start; nothing the user saved is touched.
      ctx.autosave();
    } else {
      recovery.finish();  // a clean exit: nothing to recover next time
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  if (const int signal = pendingInterrupt()) exitBySignal(signal);
  return exitCode;
}

}  // namespace glow::ui
