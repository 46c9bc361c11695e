#pragma once
// The solve's speed-versus-accuracy trade as a small log-log plot (issue 17): the error of the
// strands' emitted power against the time to solve the scene, one marker per integrator and
// table step count (filled: the default policy; ring: raw), the Pareto front joined, the scene's
// own choice ringed, unmeasured candidates (estimated above the budget) hollow at their estimated
// time along the top. Stale figures (the physics changed since they were measured) are greyed.
#include <imgui.h>

#include "discharge/solve_trade.h"

namespace glow::ui {

// Where the plot puts its points: log10 of time across, log10 of error up.
struct TradePlotLayout {
  ImVec2 min, max;          // the plotting area on screen
  double logTime0 = 0, logTime1 = 1, logError0 = -10, logError1 = 0;
  ImVec2 at(const TradePoint& p) const;
};
// The layout of a plot drawn at `origin` (screen), `size` pixels, margins included.
TradePlotLayout tradePlotLayout(const SolveTrade& trade, ImVec2 origin, ImVec2 size);

// A solve longer than this says so before it runs (the confirmation of a click, the tooltips).
inline constexpr double kLongSolveMs = 1000.0;

// Draws the plot at the cursor, `size` pixels; returns the point clicked this frame, or null.
const TradePoint* drawTradePlot(const SolveTrade& trade, bool stale, ImVec2 size);

// "euler, 64 steps, default policy: error 3.2e-05, 12 ms (measured on 48 of 1000 strands)".
std::string describeTradePoint(const SolveTrade& trade, const TradePoint& p);

}  // namespace glow::ui
