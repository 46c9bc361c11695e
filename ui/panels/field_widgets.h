#pragma once
// ImGui widgets for any settings struct with visitFields (engine/core/field_visitors.h): the same
// list of keys, ranges and meanings that drives the preset reader draws the editor's panels, with
// the meaning as the tooltip. Wide positive ranges get logarithmic sliders, as in Houdini.
#include <functional>
#include <string>
#include <string_view>
#include <utility>

#include <imgui.h>

#include "core/field_visitors.h"
#include "editor/editor_context.h"

namespace glow::ui {

// "control_jitter" -> "Control jitter".
std::string fieldLabel(const char* key);
void fieldTooltip(const char* doc);

// Values a wedge over a field starts from: an enum's or a boolean's every choice; a number's
// current value times 1/4 to 4 in 5 log steps when its range is positive, else +-1 (or
// +-|value|) around it, clamped to the field's range; an integer's, whole numbers that stay
// distinct after rounding.
WedgeAxisField defaultWedgeAxis(const std::string& pointer, double value, Range range, bool integer);

struct FieldEditor {
  bool changed = false;
  // Where these fields are in the preset ("/camera"). With `wedge` set, numeric, enum and
  // boolean fields get a right-click menu whose "Wedge this" hands `wedge` their axis.
  std::string pointer;
  std::function<void(const WedgeAxisField&)> wedge;
  void offerWedge(const char* key, const WedgeAxisField& axis);
  // Why a key changes nothing in the current mode, or nullptr (engine: unusedBecause): such a
  // control is drawn disabled, the reason first in its tooltip. Keys are relative to where the
  // visit began, nested ones with their struct's key ("solver/tolerance").
  std::function<const char*(std::string_view key)> unusedBecause;
  std::string nested;  // "" or the keys of the structs being visited, "solver/"
  // What choosing `choice` of the enum `key` would do, shown when its item is hovered in the
  // combo ("" for nothing): the solve trade's estimate for an integrator, before it runs.
  std::function<std::string(std::string_view key, const char* choice)> choiceNote;

  // One field's widget scope: disabled (until it ends) when its key is unused; `tip` is its tooltip.
  struct FieldScope {
    bool disabled = false;
    std::string tip;
    FieldScope(bool disabled_, std::string tip_) : disabled(disabled_), tip(std::move(tip_)) {}
    FieldScope(const FieldScope&) = delete;
    ~FieldScope() {
      if (disabled) ImGui::EndDisabled();
    }
  };
  FieldScope beginField(const char* key, const char* doc) const;

  void operator()(const char* k, double& f, Range r, const char* doc);
  void operator()(const char* k, int64_t& f, Range r, const char* doc);
  void operator()(const char* k, Vec3& f, Range r, const char* doc);
  void operator()(const char* k, Vec2& f, Range r, const char* doc);
  void operator()(const char* k, bool& f, const char* doc);
  void operator()(const char* k, std::string& f, const char* doc);
  void operator()(const char* k, uint64_t& f, const char* doc);
  template <class T>
    requires HasFields<T>
  void operator()(const char* k, T& f, const char* doc) {
    const std::string label = fieldLabel(k);
    const bool open = ImGui::TreeNodeEx(label.c_str(), ImGuiTreeNodeFlags_DefaultOpen);
    fieldTooltip(doc);
    if (!open) return;
    const std::string outer = pointer, outerNested = nested;
    pointer += std::string("/") + k;
    nested += std::string(k) + "/";
    f.visitFields(*this);
    pointer = outer;
    nested = outerNested;
    ImGui::TreePop();
  }
  template <class E>
  void operator()(const char* k, E& f, const Choices<E>& c, const char* doc) {
    const FieldScope scope = beginField(k, doc);
    const std::string label = fieldLabel(k);
    if (ImGui::BeginCombo(label.c_str(), c.nameOf(f))) {
      for (const auto& [name, value] : c.names)
        if (ImGui::Selectable(name, value == f)) {
          f = value;
          changed = true;
        } else if (choiceNote && ImGui::IsItemHovered()) {
          const std::string note = choiceNote(nested + k, name);
          if (!note.empty()) ImGui::SetTooltip("%s", note.c_str());
        }
      ImGui::EndCombo();
    }
    fieldTooltip(scope.tip.c_str());
    WedgeAxisField axis;
    for (const auto& [name, value] : c.names) axis.list += (axis.list.empty() ? "" : ",") + std::string(name);
    offerWedge(k, axis);
  }
};

// Draws every field of `value`; true when the user changed one. `pointer` is where `value` is
// in the preset, for "Wedge this" (no menu when `wedge` is empty).
template <class T>
bool editFields(T& value, const std::string& pointer = "", const std::function<void(const WedgeAxisField&)>& wedge = {}) {
  FieldEditor editor;
  editor.pointer = pointer;
  editor.wedge = wedge;
  value.visitFields(editor);
  return editor.changed;
}

}  // namespace glow::ui
