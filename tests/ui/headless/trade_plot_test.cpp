// The solve trade's plot (panels/trade_plot.h) on the mock backend (headless ImGui): a click on a
// point chooses that point, a click beside every point chooses nothing, hovering a point opens
// its tooltip, and the points sit where their time and error say (faster left, more accurate low).
#include <gtest/gtest.h>

#include "editor/editor_context.h"
#include "headless_imgui.h"
#include "io/preset.h"
#include "panels/panels.h"
#include "panels/trade_plot.h"

namespace glow::ui {
namespace {

SolveTrade syntheticTrade() {
  SolveTrade t;
  t.strands = 1000;
  t.sampled = 48;
  auto add = [&](Integrator i, int64_t steps, double ms, double error, bool measured) {
    TradePoint p;
    p.solver.integrator = i;
    p.solver.steps = steps;
    p.solveMs = p.estimatedMs = ms;
    p.relativeError = error;
    p.measured = measured;
    p.estimatedEvaluations = static_cast<int64_t>(ms * 1e4);
    t.points.push_back(p);
  };
  add(Integrator::Exponential, 16, 3.0, 1e-7, true);
  add(Integrator::RK4, 64, 12.0, 1e-5, true);
  add(Integrator::Midpoint, 256, 200.0, 3e-3, true);
  add(Integrator::ForwardEuler, 16, 25000.0, 0.0, false);  // estimated only: on the top edge
  markParetoFront(t.points);
  return t;
}

TEST(TradePlot, AClickOnAPointChoosesItAndBesideThemNothing) {
  const SolveTrade trade = syntheticTrade();
  test::HeadlessImGui gui;
  const TradePoint* clicked = nullptr;
  ImVec2 origin;
  const ImVec2 size(420, 300);
  auto draw = [&] {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(600, 500));
    ImGui::Begin("Properties");
    origin = ImGui::GetCursorScreenPos();
    if (const TradePoint* p = drawTradePlot(trade, false, size)) clicked = p;
    ImGui::End();
  };
  gui.frame(draw);
  const TradePlotLayout layout = tradePlotLayout(trade, origin, size);
  // Faster is left, more accurate is lower; the unmeasured one is on the top edge.
  EXPECT_LT(layout.at(trade.points[0]).x, layout.at(trade.points[1]).x);
  EXPECT_GT(layout.at(trade.points[0]).y, layout.at(trade.points[1]).y);
  EXPECT_FLOAT_EQ(layout.at(trade.points[3]).y, layout.min.y);
  for (const TradePoint& p : trade.points) {
    clicked = nullptr;
    gui.click(layout.at(p), 0, draw);
    ASSERT_EQ(clicked, &p) << toString(p.solver.integrator);
  }
  clicked = nullptr;
  const ImVec2 empty(layout.max.x - 4.0f, layout.max.y - 4.0f);  // far from every point
  gui.click(empty, 0, draw);
  EXPECT_EQ(clicked, nullptr);
  // Hovering the RK4 point opens the tooltip that says what choosing it means.
  ImGui::GetIO().MousePos = layout.at(trade.points[1]);
  for (int i = 0; i < 3; ++i) gui.frame(draw);
  ImGuiWindow* tip = ImGui::FindWindowByName("##Tooltip_00");
  ASSERT_NE(tip, nullptr);
  EXPECT_TRUE(tip->Active || tip->WasActive);
  EXPECT_NE(describeTradePoint(trade, trade.points[1]).find("rk4, 64 steps, default policy: error 1e-05"), std::string::npos)
      << describeTradePoint(trade, trade.points[1]);
  EXPECT_NE(describeTradePoint(trade, trade.points[3]).find("estimated from the step bound"), std::string::npos);
}

TEST(TradePlot, ChoosingAPointIsOneUndoableEditAndALongOneAsksFirst) {
  const SolveTrade trade = syntheticTrade();
  EditorContext ctx;
  ctx.document.reset(readPresetFile(std::string(GLOW_RESOURCE_DIR) + "/default.json"), "");
  ctx.document.edit([&] {
    Scene s = ctx.document.scene();
    s.discharge.solver.accuracy = 1e-3;  // a target set: choosing a fixed solve clears it
    return s;
  }());
  ctx.document.commitEdit();
  const Json before = presetToJson(ctx.document.scene());
  ASSERT_TRUE(chooseTradePoint(ctx, trade, trade.points[1]));  // rk4, 64 steps, 12 ms
  const SolverSettings& s = ctx.document.scene().discharge.solver;
  EXPECT_EQ(s.integrator, Integrator::RK4);
  EXPECT_EQ(s.steps, 64);
  EXPECT_EQ(s.accuracy, 0.0);
  ctx.document.undo();
  EXPECT_EQ(presetToJson(ctx.document.scene()), before) << "one undo step";

  // Euler at 25 s: nothing changes until the dialog's "Solve with it".
  EXPECT_FALSE(chooseTradePoint(ctx, trade, trade.points[3]));
  EXPECT_EQ(presetToJson(ctx.document.scene()), before);
  ASSERT_TRUE(ctx.longSolveChoice);
  EXPECT_NE(ctx.longSolveText.find("about 25 s"), std::string::npos) << ctx.longSolveText;
  confirmLongSolve(ctx);
  EXPECT_EQ(ctx.document.scene().discharge.solver.integrator, Integrator::ForwardEuler);
  EXPECT_FALSE(ctx.longSolveChoice);
  ctx.document.undo();
  EXPECT_EQ(presetToJson(ctx.document.scene()), before);
}

}  // namespace
}  // namespace glow::ui
