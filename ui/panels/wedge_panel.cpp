#include "panels/wedge_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <filesystem>

#include "io/atomic_file.h"
#include "io/preset.h"
#include "panels/panels.h"

namespace glow::ui {

namespace {

// Where the Wedge panel opens: over the viewport's top left (the outliner is 240 wide).
const ImVec2 kPanelPos(250, 60);
constexpr float kPanelWidth = 420;

// The request the panel's fields describe, for the document's scene as it is now.
WedgeRequest requestOf(const EditorContext& ctx) {
  WedgeRequest r;
  r.base = ctx.document.scene();
  r.presetName = ctx.document.path().empty() ? "untitled" : std::filesystem::path(ctx.document.path()).filename().string();
  const Json preset = presetToJson(r.base);
  for (const WedgeAxisField& a : ctx.wedge.axes) r.axes.push_back(parseWedgeAxis(a.pointer + "=" + a.spec(), preset));
  r.combination = ctx.wedge.zip ? WedgeCombination::Zip : WedgeCombination::Product;
  r.width = ctx.wedge.width;
  r.height = ctx.wedge.height;
  r.spp = ctx.wedge.spp;
  if (ctx.wedge.bySeconds) r.seconds = ctx.wedge.seconds;
  return r;
}

}  // namespace

void wedgeThis(EditorContext& ctx, const WedgeAxisField& axis) {
  WedgePanelState& w = ctx.wedge;
  auto same = std::find_if(w.axes.begin(), w.axes.end(), [&](const WedgeAxisField& a) { return a.pointer == axis.pointer; });
  if (same != w.axes.end()) *same = axis;
  else w.axes.push_back(axis);
  w.open = true;
}

bool startWedge(EditorContext& ctx) {
  try {
    ctx.wedgeJob.start(requestOf(ctx));
  } catch (const GlowError& e) {
    ctx.reportError(std::string("wedge: ") + e.what());
    return false;
  }
  ctx.wedge.sheetOpen = true;
  ctx.wedge.message.clear();
  return true;
}

bool adoptWedgeCell(EditorContext& ctx, size_t point) {
  const auto sheet = ctx.wedgeJob.latest();
  if (!sheet || point >= sheet->points.size()) {
    ctx.reportError("wedge: no point " + std::to_string(point) + " in the contact sheet");
    return false;
  }
  // The cell's values onto the scene as it is now, as one edit (one undo step).
  Scene scene = ctx.document.scene();
  try {
    for (const PresetEdit& e : sheet->points[point].edits) scene = applyPresetEdit(scene, e, "adopt " + e.text());
  } catch (const GlowError& e) {
    ctx.reportError(e.what());
    return false;
  }
  ctx.document.apply(scene);
  std::string values;
  for (const PresetEdit& e : sheet->points[point].edits) values += (values.empty() ? "" : ", ") + e.text();
  ctx.wedge.message = "adopted " + values;
  return true;
}

bool exportWedgeSheet(EditorContext& ctx, const std::string& path) {
  const auto sheet = ctx.wedgeJob.latest();
  try {
    if (!sheet) throw GlowError("there is no contact sheet yet: render a wedge first");
    writePng(path, sheet->image);
  } catch (const GlowError& e) {
    ctx.reportError(e.what());
    return false;
  }
  ctx.wedge.message = "exported " + path;
  return true;
}

bool exportWedgeCommand(EditorContext& ctx, const std::string& path) {
  const auto sheet = ctx.wedgeJob.latest();
  try {
    if (!sheet) throw GlowError("there is no wedge yet: render one first");
    const std::string preset = ctx.document.path();
    if (preset.empty()) throw GlowError("save the preset first: the command line reads it from its file");
    const std::string out = std::filesystem::path(preset).stem().string() + "-wedge";
    ctx.wedge.command = wedgeCommandLine(sheet->request, std::filesystem::absolute(preset).string(),
                                         readPresetFile(preset), out);
    if (!path.empty())
      writeFileAtomically(path, [&](std::ostream& o) { o << "#!/bin/sh\n# The Wedge panel's sheet, rendered by glow wedge (docs/wedge.md)\n" << ctx.wedge.command << "\n"; });
  } catch (const std::exception& e) {
    ctx.reportError(std::string("wedge command: ") + e.what());
    return false;
  }
  ctx.wedge.message = path.empty() ? "copied the glow wedge command" : "wrote " + path;
  return true;
}

void WedgeWindows::draw(EditorContext& ctx) {
  if (ctx.wedge.open) drawPanel(ctx);
  if (ctx.wedge.sheetOpen) drawSheet(ctx);
}

void WedgeWindows::drawPanel(EditorContext& ctx) {
  WedgePanelState& w = ctx.wedge;
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(kPanelPos, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Wedge", &w.open)) {
    ImGui::End();
    return;
  }
  if (w.axes.empty()) ImGui::TextWrapped("Right-click a numeric or enum property and choose \"Wedge this\".");
  int remove = -1;
  for (size_t i = 0; i < w.axes.size(); ++i) {
    WedgeAxisField& a = w.axes[i];
    ImGui::PushID(static_cast<int>(i));
    ImGui::Separator();
    ImGui::TextUnformatted(a.pointer.c_str());
    ImGui::SameLine(ImGui::GetWindowWidth() - 70);
    if (ImGui::SmallButton("Remove")) remove = static_cast<int>(i);
    int mode = static_cast<int>(a.mode);
    ImGui::SetNextItemWidth(80);
    if (ImGui::Combo("##mode", &mode, "List\0Lin\0Log\0")) a.mode = WedgeAxisField::Mode(mode);
    ImGui::SameLine();
    if (a.mode == WedgeAxisField::Mode::List) {
      ImGui::SetNextItemWidth(-1);
      ImGui::InputText("##list", &a.list);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Comma-separated values, e.g. 10,30,100 or euler,rk4");
    } else {
      ImGui::SetNextItemWidth(100);
      ImGui::InputDouble("from", &a.from, 0, 0, "%.4g");
      ImGui::SameLine();
      ImGui::SetNextItemWidth(100);
      ImGui::InputDouble("to", &a.to, 0, 0, "%.4g");
      ImGui::SameLine();
      ImGui::SetNextItemWidth(70);
      ImGui::InputInt("n", &a.count);
      a.count = std::clamp(a.count, 1, 1000);
    }
    ImGui::PopID();
  }
  if (remove >= 0) w.axes.erase(w.axes.begin() + remove);
  ImGui::Separator();
  if (w.axes.size() > 1) ImGui::Checkbox("Zip (pair the i-th values instead of every combination)", &w.zip);
  ImGui::TextDisabled("Preview quality");
  ImGui::SetNextItemWidth(70);
  ImGui::InputInt("##w", &w.width, 0);
  ImGui::SameLine();
  ImGui::TextUnformatted("x");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputInt("pixels##h", &w.height, 0);
  w.width = std::clamp(w.width, 8, 4096);
  w.height = std::clamp(w.height, 8, 4096);
  ImGui::Checkbox("By time", &w.bySeconds);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  if (w.bySeconds) ImGui::InputDouble("seconds per point", &w.seconds, 0, 0, "%.2f");
  else ImGui::InputInt("samples per pixel", &w.spp, 0);
  w.spp = std::clamp(w.spp, 1, 1 << 20);
  w.seconds = std::clamp(w.seconds, 0.01, 3600.0);
  ImGui::BeginDisabled(w.axes.empty());
  if (ImGui::Button(ctx.wedgeJob.running() ? "Restart" : "Render")) startWedge(ctx);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!ctx.wedgeJob.running());
  if (ImGui::Button("Cancel")) ctx.wedgeJob.cancel();
  ImGui::EndDisabled();
  if (const auto sheet = ctx.wedgeJob.latest()) {
    ImGui::SameLine();
    ImGui::ProgressBar(sheet->points.empty() ? 0.0f : float(sheet->finished) / float(sheet->points.size()), ImVec2(-1, 0),
                       (std::to_string(sheet->finished) + " / " + std::to_string(sheet->points.size()) + " points").c_str());
    if (!sheet->error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "%s", sheet->error.c_str());
  }
  ImGui::End();
}

void WedgeWindows::drawSheet(EditorContext& ctx) {
  const auto sheet = ctx.wedgeJob.latest();
  if (!sheet) return;
  if (sheet != shown_) {  // a new cell finished: upload the newest sheet
    texture_.upload(sheet->image);
    shown_ = sheet;
  }
  // Right of the Wedge panel (kPanelPos, kPanelWidth), as large as the sheet or what is left.
  const ImGuiViewport* view = ImGui::GetMainViewport();
  const float x = kPanelPos.x + kPanelWidth + 12.0f;
  ImGui::SetNextWindowPos(ImVec2(x, kPanelPos.y), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(std::min(float(sheet->image.width) + 24.0f, view->Size.x - x - 12.0f),
                                  std::min(float(sheet->image.height) + 120.0f, view->Size.y - kPanelPos.y - 40.0f)),
                           ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Contact sheet", &ctx.wedge.sheetOpen)) {
    ImGui::End();
    return;
  }
  WedgePanelState& w = ctx.wedge;
  if (ImGui::Button("Export PNG")) exportWedgeSheet(ctx, w.pngPath);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(200);
  ImGui::InputText("##png", &w.pngPath);
  ImGui::SameLine();
  if (ImGui::Button("Copy glow wedge command") && exportWedgeCommand(ctx, "")) ImGui::SetClipboardText(w.command.c_str());
  if (!w.command.empty()) {
    ImGui::SetNextItemWidth(-1);
    ImGui::InputText("##command", &w.command, ImGuiInputTextFlags_ReadOnly);
  }
  ImGui::TextDisabled("%s", w.message.empty() ? "Click a cell to adopt its values (Ctrl+Z undoes it)." : w.message.c_str());
  // The sheet scaled to fit the window (never up), cells clickable through the sheet's geometry.
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float scale = std::min({1.0f, avail.x / std::max(1, texture_.width()), avail.y / std::max(1, texture_.height())});
  const ImVec2 size(texture_.width() * scale, texture_.height() * scale);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Image(texture_.imguiId(), size);
  const bool hovered = ImGui::IsItemHovered();
  w.hoveredCell = -1;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (size_t p = 0; p < sheet->geometry.cellRects.size(); ++p) {
    const auto& r = sheet->geometry.cellRects[p];
    const ImVec2 a(origin.x + r[0] * scale, origin.y + r[1] * scale), b(origin.x + r[2] * scale, origin.y + r[3] * scale);
    if (!sheet->done[p]) draw->AddText(ImVec2(a.x + 6, a.y + 4), IM_COL32(200, 200, 200, 200), "rendering...");
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (hovered && mouse.x >= a.x && mouse.x < b.x && mouse.y >= a.y && mouse.y < b.y) {
      w.hoveredCell = static_cast<int>(p);
      draw->AddRect(a, b, IM_COL32(255, 170, 80, 255), 0.0f, 0, 2.0f);
      std::string tip;
      for (const PresetEdit& e : sheet->points[p].edits) tip += e.text() + "\n";
      ImGui::SetTooltip("%sclick to adopt", tip.c_str());
      if (ImGui::IsMouseClicked(0)) adoptWedgeCell(ctx, p);
    }
  }
  ImGui::End();
}

}  // namespace glow::ui
