#pragma once
// ImGui widgets for any settings struct with visitFields (engine/core/field_visitors.h): the same
// list of keys, ranges and meanings that drives the preset reader draws the editor's panels, with
// the meaning as the tooltip. Wide positive ranges get logarithmic sliders, as in Houdini.
#include <string>

#include <imgui.h>

#include "core/field_visitors.h"

namespace glow::ui {

// "control_jitter" -> "Control jitter".
std::string fieldLabel(const char* key);
void fieldTooltip(const char* doc);

struct FieldEditor {
  bool changed = false;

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
    f.visitFields(*this);
    ImGui::TreePop();
  }
  template <class E>
  void operator()(const char* k, E& f, const Choices<E>& c, const char* doc) {
    const std::string label = fieldLabel(k);
    if (ImGui::BeginCombo(label.c_str(), c.nameOf(f))) {
      for (const auto& [name, value] : c.names)
        if (ImGui::Selectable(name, value == f)) {
          f = value;
          changed = true;
        }
      ImGui::EndCombo();
    }
    fieldTooltip(doc);
  }
};

// Draws every field of `value`; true when the user changed one.
template <class T>
bool editFields(T& value) {
  FieldEditor editor;
  value.visitFields(editor);
  return editor.changed;
}

}  // namespace glow::ui
