#include "panels/trade_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace glow::ui {

namespace {

// Errors below this are drawn on the floor (an exact solve has error 0, or rounding's).
constexpr double kErrorFloor = 1e-12;

ImU32 integratorColour(Integrator i, float alpha) {
  static const ImVec4 colours[] = {{0.95f, 0.45f, 0.35f, 1}, {0.95f, 0.75f, 0.3f, 1}, {0.45f, 0.8f, 0.4f, 1},
                                   {0.4f, 0.7f, 0.95f, 1},   {0.8f, 0.55f, 0.95f, 1}};
  ImVec4 c = colours[static_cast<size_t>(i) % 5];
  c.w = alpha;
  return ImGui::ColorConvertFloat4ToU32(c);
}

double logError(const TradePoint& p) { return std::log10(std::max(p.relativeError, kErrorFloor)); }
double logTime(const TradePoint& p) { return std::log10(std::max(p.solveMs, 1e-3)); }

}  // namespace

ImVec2 TradePlotLayout::at(const TradePoint& p) const {
  const double x = (logTime(p) - logTime0) / (logTime1 - logTime0);
  // Unmeasured points have no error: they sit on the top edge, at their estimated time.
  const double y = p.measured ? (logError(p) - logError0) / (logError1 - logError0) : 1.0;
  return ImVec2(min.x + static_cast<float>(x) * (max.x - min.x), max.y - static_cast<float>(y) * (max.y - min.y));
}

TradePlotLayout tradePlotLayout(const SolveTrade& trade, ImVec2 origin, ImVec2 size) {
  // Room for the title above, the error labels left and the time labels and title below.
  const float font = ImGui::GetFontSize();
  TradePlotLayout l;
  l.min = ImVec2(origin.x + 3.2f * font, origin.y + 1.4f * font);
  l.max = ImVec2(origin.x + size.x - 0.8f * font, origin.y + size.y - 2.6f * font);
  double t0 = 1e300, t1 = -1e300, e0 = 1e300, e1 = -1e300;
  for (const TradePoint& p : trade.points) {
    t0 = std::min(t0, logTime(p));
    t1 = std::max(t1, logTime(p));
    if (!p.measured) continue;
    e0 = std::min(e0, logError(p));
    e1 = std::max(e1, logError(p));
  }
  if (t0 > t1) t0 = 0, t1 = 1;
  if (e0 > e1) e0 = -6, e1 = 0;
  // Whole decades, with room around the points.
  l.logTime0 = std::floor(t0 - 0.2);
  l.logTime1 = std::ceil(t1 + 0.2);
  l.logError0 = std::floor(e0 - 0.3);
  l.logError1 = std::ceil(e1 + 0.6);  // the top band holds the unmeasured ones
  return l;
}

std::string describeTradePoint(const SolveTrade& trade, const TradePoint& p) {
  char buffer[320];
  char target[64];
  std::snprintf(target, sizeof target, "accuracy target %g (chosen per strand)", p.solver.accuracy);
  const std::string what = p.solver.accuracy > 0.0
                               ? std::string(target)
                               : std::string(toString(p.solver.integrator)) + ", " + std::to_string(p.solver.steps) +
                                     " steps, " + std::string(toString(p.solver.policy)) + " policy";
  char time[32];
  if (p.solveMs >= 1000.0) std::snprintf(time, sizeof time, "%.3g s", p.solveMs / 1000.0);
  else std::snprintf(time, sizeof time, "%.3g ms", p.solveMs);
  if (p.measured)
    std::snprintf(buffer, sizeof buffer, "%s: error %.2g, %s to solve all %zu strands (measured on %zu)", what.c_str(),
                  p.relativeError, time, trade.strands, trade.sampled);
  else
    std::snprintf(buffer, sizeof buffer, "%s: about %s to solve (estimated from the step bound, %lld evaluations on %zu strands); not run",
                  what.c_str(), time, static_cast<long long>(p.estimatedEvaluations), trade.sampled);
  return buffer;
}

const TradePoint* drawTradePlot(const SolveTrade& trade, bool stale, ImVec2 size) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("trade plot", size);
  const bool hovered = ImGui::IsItemHovered(), clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float font = ImGui::GetFontSize();
  const TradePlotLayout l = tradePlotLayout(trade, origin, size);
  const ImVec2 min = l.min, max = l.max;
  const float alpha = stale ? 0.3f : 1.0f;
  const ImU32 axis = ImGui::GetColorU32(ImGuiCol_TextDisabled), text = ImGui::GetColorU32(ImGuiCol_Text, alpha);
  draw->AddRect(min, max, axis);
  // Decade grid and labels.
  // Every decade gets a line; labels every decade, or every other one when they would crowd.
  const int labelEvery = l.logTime1 - l.logTime0 > 6.0 ? 2 : 1;
  for (double d = l.logTime0; d <= l.logTime1 + 1e-9; d += 1.0) {
    const float x = min.x + static_cast<float>((d - l.logTime0) / (l.logTime1 - l.logTime0)) * (max.x - min.x);
    draw->AddLine(ImVec2(x, min.y), ImVec2(x, max.y), ImGui::GetColorU32(ImGuiCol_Border, 0.5f));
    if (static_cast<int>(std::lround(d - l.logTime0)) % labelEvery != 0) continue;
    char label[16];
    if (d >= 4.0 || d <= -3.0) std::snprintf(label, sizeof label, "1e%d", static_cast<int>(d));
    else std::snprintf(label, sizeof label, "%g", std::pow(10.0, d));
    draw->AddText(ImVec2(x - 0.5f * ImGui::CalcTextSize(label).x, max.y + 0.1f * font), axis, label);
  }
  for (double d = l.logError0; d <= l.logError1 + 1e-9; d += 2.0) {
    const float y = max.y - static_cast<float>((d - l.logError0) / (l.logError1 - l.logError0)) * (max.y - min.y);
    draw->AddLine(ImVec2(min.x, y), ImVec2(max.x, y), ImGui::GetColorU32(ImGuiCol_Border, 0.5f));
    char label[16];
    std::snprintf(label, sizeof label, "1e%d", static_cast<int>(d));
    draw->AddText(ImVec2(origin.x, y - 0.5f * font), axis, label);
  }
  draw->AddText(ImVec2(min.x, max.y + 1.3f * font), axis, "time to solve every strand (ms)");
  draw->AddText(ImVec2(origin.x, origin.y), axis, "relative error of each strand's emitted power (max)");
  // The Pareto front, joined in order of time.
  std::vector<const TradePoint*> front;
  for (const TradePoint& p : trade.points)
    if (p.paretoOptimal) front.push_back(&p);
  std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->solveMs < b->solveMs; });
  for (size_t i = 1; i < front.size(); ++i)
    draw->AddLine(l.at(*front[i - 1]), l.at(*front[i]), ImGui::GetColorU32(ImGuiCol_PlotLines, alpha), 1.5f);
  // The points; the one under the mouse is the nearest within a few pixels.
  const TradePoint* nearest = nullptr;
  float nearestDistance = 0.6f * font;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const float r = 0.28f * font;
  for (const TradePoint& p : trade.points) {
    const ImVec2 c = l.at(p);
    const ImU32 colour = integratorColour(p.solver.integrator, alpha);
    if (!p.measured) draw->AddCircle(c, r, colour, 0, 1.0f);
    else if (p.solver.policy == StabilityPolicy::Raw) draw->AddCircle(c, r, colour, 0, 2.0f);
    else draw->AddCircleFilled(c, r, colour);
    if (p.current) draw->AddCircle(c, 2.2f * r, text, 0, 2.0f);
    const float dx = c.x - mouse.x, dy = c.y - mouse.y, distance = std::sqrt(dx * dx + dy * dy);
    if (hovered && distance < nearestDistance) {
      nearestDistance = distance;
      nearest = &p;
    }
  }
  // The legend under the plot: one swatch per integrator, then the markers.
  for (Integrator i : TradeOptions{}.integrators) {
    const std::string name(toString(i));
    const ImVec2 at = ImGui::GetCursorScreenPos();
    draw->AddCircleFilled(ImVec2(at.x + r, at.y + 0.5f * font), r, integratorColour(i, alpha));
    ImGui::Dummy(ImVec2(2.4f * r, font));
    ImGui::SameLine(0.0f, 0.2f * font);
    ImGui::TextUnformatted(name.c_str());
    ImGui::SameLine(0.0f, 0.8f * font);
  }
  ImGui::NewLine();
  ImGui::TextDisabled("filled: default policy; ring: raw; top: not run");
  if (nearest) {
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(describeTradePoint(trade, *nearest).c_str());
    if (stale) ImGui::TextDisabled("stale: the physics changed since this was measured");
    ImGui::TextDisabled(nearest->solveMs > kLongSolveMs ? "click to choose it (it asks first: a long solve)" : "click to choose it");
    ImGui::EndTooltip();
  }
  return clicked ? nearest : nullptr;
}

}  // namespace glow::ui
