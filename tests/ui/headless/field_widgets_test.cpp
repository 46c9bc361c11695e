// "Wedge this" on the mock backend (headless ImGui): a right click on a property's widget opens
// its menu, and choosing "Wedge this" hands the Wedge panel the field's JSON pointer and values
// to start from, the ones a glow wedge --vary of that pointer accepts.
#include <gtest/gtest.h>

#include <map>
#include <optional>

#include "headless_imgui.h"
#include "io/preset.h"
#include "panels/field_widgets.h"
#include "pipeline/wedge.h"

namespace glow::ui {
namespace {

// FieldEditor that also keeps where each top-level widget was drawn, and whether disabled, by key.
struct PlacedFields : FieldEditor {
  std::map<std::string, ImRect> rects;
  std::map<std::string, bool> disabled;
  template <class... A>
  void operator()(const char* k, A&&... a) {
    FieldEditor::operator()(k, std::forward<A>(a)...);
    rects[k] = ImRect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    disabled[k] = (GImGui->LastItemData.InFlags & ImGuiItemFlags_Disabled) != 0;
  }
};

// Right-clicks the widget of `key` in `settings`' panel and chooses "Wedge this".
template <class Settings>
std::optional<WedgeAxisField> wedgeThisOn(Settings& settings, const std::string& pointer, const std::string& key) {
  test::HeadlessImGui gui;
  std::optional<WedgeAxisField> chosen;
  PlacedFields placed;
  auto draw = [&] {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(600, 700));
    ImGui::Begin("Properties");
    placed.pointer = pointer;
    placed.wedge = [&](const WedgeAxisField& axis) { chosen = axis; };
    settings.visitFields(placed);
    ImGui::End();
  };
  gui.frame(draw);
  const ImRect widget = placed.rects.at(key);
  EXPECT_EQ(test::HeadlessImGui::openPopup(), nullptr);
  gui.click(widget.GetCenter(), 1, draw);
  ImGuiWindow* menu = test::HeadlessImGui::openPopup();
  if (!menu) {
    ADD_FAILURE() << "a right click on " << key << " opened no menu";
    return std::nullopt;
  }
  EXPECT_FALSE(chosen) << "the menu is open, nothing chosen yet";
  // "Wedge this" is the menu's only item, at its top left inside the padding.
  const ImVec2 item(menu->Pos.x + ImGui::GetStyle().WindowPadding.x + 8,
                    menu->Pos.y + ImGui::GetStyle().WindowPadding.y + ImGui::GetFontSize() * 0.5f);
  gui.click(item, 0, draw);
  EXPECT_EQ(test::HeadlessImGui::openPopup(), nullptr) << "choosing closes the menu";
  return chosen;
}

TEST(WedgeThis, ARightClickOnANumberOffersItsPointerAndALogRangeAroundIt) {
  DischargeSettings d;
  d.alpha0 = 100.0;
  const auto axis = wedgeThisOn(d, "/meshes/1/discharge", "alpha0");
  ASSERT_TRUE(axis);
  EXPECT_EQ(axis->pointer, "/meshes/1/discharge/alpha0");
  EXPECT_EQ(axis->mode, WedgeAxisField::Mode::Log);
  EXPECT_EQ(axis->spec(), "log:25:400:5");
}

TEST(WedgeThis, AnEnumOffersEveryChoiceAndAnIntegerWholeNumbers) {
  SolverSettings s;
  const auto integrator = wedgeThisOn(s, "/discharge/solver", "integrator");
  ASSERT_TRUE(integrator);
  EXPECT_EQ(integrator->pointer, "/discharge/solver/integrator");
  EXPECT_EQ(integrator->spec(), "euler,midpoint,rk4,rk45,exponential");
  s.steps = 16;
  const auto steps = wedgeThisOn(s, "/discharge/solver", "steps");
  ASSERT_TRUE(steps);
  EXPECT_EQ(steps->pointer, "/discharge/solver/steps");
  EXPECT_EQ(steps->spec(), "log:4:64:5");
}

TEST(WedgeThis, NoMenuWithoutAWedgePanel) {
  test::HeadlessImGui gui;
  DischargeSettings d;
  PlacedFields placed;  // no `wedge` (a panel drawn without the Wedge panel): no menu
  auto draw = [&] {
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(600, 700));
    ImGui::Begin("Properties");
    d.visitFields(placed);
    ImGui::End();
  };
  gui.frame(draw);
  gui.click(placed.rects.at("alpha0").GetCenter(), 1, draw);
  EXPECT_EQ(test::HeadlessImGui::openPopup(), nullptr);
}

// Whatever a field holds, the axis it starts from is one glow wedge accepts: inside the field's
// range, and for an integer no two values equal after rounding (which --vary rejects).
TEST(WedgeThis, TheStartingAxisOfEveryValueIsAValidVary) {
  Scene scene;
  const Json preset = presetToJson(scene);
  for (const double value : {0.0, 1.0, 2.0, 3.0, 7.0, 16.0, 1000.0, 1e6})
    for (const Range range : {Range{1, 1e6}, Range{0, 8}, Range{1, 6}, Range{0, 1e9}}) {
      if (!range.contains(value)) continue;
      const WedgeAxisField axis = defaultWedgeAxis("/discharge/solver/steps", value, range, true);
      SCOPED_TRACE(axis.spec() + " from " + std::to_string(value) + " in " + range.describe());
      WedgeAxis parsed;
      ASSERT_NO_THROW(parsed = parseWedgeAxis(axis.pointer + "=" + axis.spec(), preset));
      for (const Json& v : parsed.values) {
        EXPECT_TRUE(v.is_number_integer());
        EXPECT_TRUE(range.contains(v.get<double>()));
      }
      ASSERT_NO_THROW(expandWedge({parsed}, WedgeCombination::Product));
    }
  for (const double value : {-3.0, 0.0, 0.01, 100.0})
    for (const Range range : {Range{}, Range{0, 1}, Range{-5, 5}, Range{1e-3, 1e7}}) {
      if (!range.contains(value)) continue;
      const WedgeAxisField axis = defaultWedgeAxis("/discharge/alpha0", value, range, false);
      EXPECT_GE(axis.from, range.lo);
      EXPECT_LE(axis.to, range.hi);
      EXPECT_LE(axis.from, value);
      EXPECT_GE(axis.to, value);
    }
}

TEST(WedgeAxisField, SpecAndFromSpecReadEachOtherBack) {
  for (const std::string spec : {"log:25:400:5", "lin:-1:1:3", "10,30,100", "euler,rk4", "lin:1:2", "log:a:b:3"}) {
    const WedgeAxisField axis = WedgeAxisField::fromSpec("/discharge/alpha0", spec);
    EXPECT_EQ(axis.spec(), spec);
  }
  EXPECT_EQ(WedgeAxisField::fromSpec("/x", "log:25:400:5").mode, WedgeAxisField::Mode::Log);
  EXPECT_EQ(WedgeAxisField::fromSpec("/x", "lin:1:2").mode, WedgeAxisField::Mode::List);  // malformed: --vary says why
}

// Controls that do nothing in the current mode (unusedBecause) are drawn disabled: a click on
// them changes nothing, hovering shows why; the same click on a control in use changes it.
TEST(UnusedControls, AreDisabledAClickChangesNothingAndTheTooltipSaysWhy) {
  for (IonizationSource mode : {IonizationSource::Direct, IonizationSource::Townsend}) {
    test::HeadlessImGui gui;
    DischargeSettings d;
    d.ionization = mode;
    PlacedFields placed;
    auto draw = [&] {
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(600, 700));
      ImGui::Begin("Properties");
      placed.unusedBecause = [&d](std::string_view key) { return unusedBecause(d, key); };
      d.visitFields(placed);
      ImGui::End();
    };
    gui.frame(draw);
    const bool direct = mode == IonizationSource::Direct;
    const char* unused = direct ? "pressure" : "alpha0";
    const char* used = direct ? "alpha0" : "pressure";
    EXPECT_TRUE(placed.disabled.at(unused)) << unused;
    EXPECT_FALSE(placed.disabled.at(used)) << used;
    EXPECT_FALSE(placed.disabled.at("beta"));
    const DischargeSettings before = d;
    // A press and a drag to the left: a slider follows the mouse, a drag field changes with it.
    auto dragLeft = [&](const ImRect& r) {
      ImGuiIO& io = ImGui::GetIO();
      io.MousePos = ImVec2(r.Min.x + 0.3f * r.GetWidth(), r.GetCenter().y);
      gui.frame(draw);
      io.MouseDown[0] = true;
      gui.frame(draw);
      for (int i = 1; i <= 10; ++i) {
        io.MousePos.x -= 8.0f;
        gui.frame(draw);
      }
      io.MouseDown[0] = false;
      gui.frame(draw);
    };
    dragLeft(placed.rects.at(unused));
    EXPECT_EQ(d, before) << "a drag on the disabled " << unused << " changed the settings";
    dragLeft(placed.rects.at(used));
    EXPECT_NE(d, before) << "the same drag on " << used << " changes it";
    const ImRect u = placed.rects.at(unused);
    // Hovering the disabled control opens its tooltip.
    ImGui::GetIO().MousePos = u.GetCenter();
    for (int i = 0; i < 40; ++i) gui.frame(draw);  // past the hover delay
    ImGuiWindow* tip = ImGui::FindWindowByName("##Tooltip_00");
    ASSERT_NE(tip, nullptr) << "no tooltip over the disabled " << unused;
    EXPECT_TRUE(tip->Active || tip->WasActive);
  }
}

TEST(UnusedControls, TheReasonsFollowTheMode) {
  DischargeSettings d;
  d.ionization = IonizationSource::Direct;
  EXPECT_NE(unusedBecause(d, "pressure"), nullptr);
  EXPECT_NE(unusedBecause(d, "root_field"), nullptr);
  EXPECT_EQ(unusedBecause(d, "alpha0"), nullptr);
  d.ionization = IonizationSource::Townsend;
  EXPECT_EQ(unusedBecause(d, "pressure"), nullptr);
  EXPECT_NE(std::string(unusedBecause(d, "eta")).find("townsend"), std::string::npos);
  EXPECT_EQ(unusedBecause(d, "falloff_length"), nullptr);
  d.field = FieldProfile::Uniform;
  EXPECT_NE(unusedBecause(d, "falloff_length"), nullptr);
  EXPECT_NE(unusedBecause(d, "solver/tolerance"), nullptr);  // exponential: no per-step tolerance
  d.solver.integrator = Integrator::DormandPrince45;
  EXPECT_EQ(unusedBecause(d, "solver/tolerance"), nullptr);
  d.solver.accuracy = 1e-3;  // the solver chooses: integrator, policy, tolerance and steps do nothing
  for (const char* key : {"solver/integrator", "solver/policy", "solver/tolerance", "solver/steps"})
    EXPECT_NE(std::string(unusedBecause(d, key)).find("accuracy"), std::string::npos) << key;
  EXPECT_EQ(unusedBecause(d, "solver/accuracy"), nullptr);  // never the key that switches back
  EXPECT_EQ(unusedBecause(d, "ionization"), nullptr);
  EXPECT_EQ(unusedBecause(d, "field"), nullptr);
}

}  // namespace
}  // namespace glow::ui
