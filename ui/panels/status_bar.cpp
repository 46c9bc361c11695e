// The status bar: samples, samples per second, elapsed time, what the pipeline is doing.
#include <imgui.h>

#include "panels/panels.h"

namespace glow::ui {

void drawStatusBar(EditorContext& ctx, const WindowLayout& layout) {
  ImGui::SetNextWindowPos(ImVec2(0, layout.height - layout.statusHeight));
  ImGui::SetNextWindowSize(ImVec2(layout.width, layout.statusHeight));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const auto frame = ctx.session->latestFrame();
  const LiveStatus status = ctx.session->status();
  const bool current = frame && frame->generation == status.submitted;
  if (!frame) {
    ImGui::Text("preparing...");
  } else {
    ImGui::Text("%s %d spp | %.2f Msamples/s | %.1f s%s", frame->preview ? "preview" : "", frame->samplesPerPixel,
                frame->samplesPerSecond * 1e-6, frame->elapsedSeconds,
                current ? (status.converged ? " | converged" : "") : " | updating...");
  }
  ImGui::SameLine();
  if (const auto stages = ctx.session->latestStages())
    ImGui::TextDisabled("| %zu strands | %s%s", stages->strands->strands.size(),
                        ctx.document.path().empty() ? "untitled" : ctx.document.path().c_str(), ctx.document.dirty() ? " *" : "");
  if (!ctx.lastMessage.empty()) {
    ImGui::SameLine();
    ImGui::TextDisabled("| %s", ctx.lastMessage.c_str());
  }
  if (!status.error.empty() && status.errorGeneration == status.submitted) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "| %s", status.error.c_str());
  }
  if (ctx.exportJob.running()) {
    ImGui::SameLine(layout.width - 330);
    ImGui::ProgressBar(static_cast<float>(ctx.exportJob.progress()), ImVec2(220, 0), "exporting");
    ImGui::SameLine();
    if (ImGui::SmallButton("Cancel")) ctx.exportJob.cancel();
  }
  ImGui::End();
}

}  // namespace glow::ui
