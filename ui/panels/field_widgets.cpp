#include "panels/field_widgets.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <imgui_stdlib.h>

namespace glow::ui {

namespace {

// Drag speed and flags for a range: logarithmic when it spans more than three decades.
struct DragStyle {
  float speed = 0.01f;
  ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp;
  bool slider = false;
};

DragStyle styleFor(Range r, double value) {
  DragStyle s;
  const bool bounded = std::isfinite(r.lo) && std::isfinite(r.hi);
  if (bounded && r.lo >= 0.0 && r.hi / std::max(r.lo, 1e-300) > 1e3 && r.hi <= 1e7) {
    s.slider = true;
    s.flags |= ImGuiSliderFlags_Logarithmic;
  } else if (bounded && r.hi - r.lo <= 1000.0) {
    s.slider = true;
  }
  s.speed = static_cast<float>(std::max(std::abs(value) * 0.01, 1e-4));
  return s;
}

}  // namespace

std::string fieldLabel(const char* key) {
  std::string s = key;
  std::replace(s.begin(), s.end(), '_', ' ');
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  // "Fov deg" reads better as "Fov (deg)".
  for (const char* unit : {" deg", " ev"}) {
    const auto pos = s.rfind(unit);
    if (pos != std::string::npos && pos + std::string(unit).size() == s.size()) s = s.substr(0, pos) + " (" + (unit + 1) + ")";
  }
  return s;
}

void fieldTooltip(const char* doc) {
  if (doc && *doc && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", doc);
}

WedgeAxisField defaultWedgeAxis(const std::string& pointer, double value, Range range, bool integer) {
  WedgeAxisField axis;
  axis.pointer = pointer;
  axis.count = 5;
  if (range.lo >= 0.0 && value > 0.0) {
    axis.mode = WedgeAxisField::Mode::Log;
    axis.from = std::max(range.lo > 0.0 ? range.lo : value / 4, value / 4);
    axis.to = std::min(range.hi, value * 4);
  } else {
    const double span = std::max(1.0, std::abs(value));
    axis.mode = WedgeAxisField::Mode::Lin;
    axis.from = std::max(range.lo, value - span);
    axis.to = std::min(range.hi, value + span);
  }
  if (integer) {
    // The values are rounded (parseWedgeAxis), and two equal after rounding are an error: log
    // steps stay only while the smallest one is at least 1, else evenly spaced whole numbers.
    axis.from = std::ceil(axis.from);
    axis.to = std::floor(axis.to);
    const double firstLogStep = axis.from * (std::pow(axis.to / axis.from, 1.0 / (axis.count - 1)) - 1.0);
    if (axis.mode == WedgeAxisField::Mode::Lin || axis.from <= 0.0 || firstLogStep < 1.0) {
      axis.mode = WedgeAxisField::Mode::Lin;
      axis.count = static_cast<int>(std::clamp(axis.to - axis.from + 1.0, 1.0, 5.0));
    }
  }
  return axis;
}

void FieldEditor::offerWedge(const char* key, const WedgeAxisField& axis) {
  if (!wedge) return;
  ImGui::PushID(key);
  if (ImGui::BeginPopupContextItem("wedge menu")) {
    if (ImGui::MenuItem("Wedge this")) {
      WedgeAxisField a = axis;
      a.pointer = pointer + "/" + key;
      wedge(a);
    }
    ImGui::EndPopup();
  }
  ImGui::PopID();
}

FieldEditor::FieldScope FieldEditor::beginField(const char* key, const char* doc) const {
  const char* reason = unusedBecause ? unusedBecause(nested + key) : nullptr;
  if (!reason) return FieldScope(false, doc ? doc : "");
  ImGui::BeginDisabled();
  return FieldScope(true, std::string("Unused: ") + reason + (doc && *doc ? std::string("\n\n") + doc : ""));
}

void FieldEditor::operator()(const char* k, double& f, Range r, const char* doc) {
  const FieldScope scope = beginField(k, doc);
  const std::string label = fieldLabel(k);
  const DragStyle s = styleFor(r, f);
  double lo = r.lo, hi = r.hi;
  const bool edited = s.slider ? ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &f, &lo, &hi, "%.4g", s.flags)
                               : ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &f, s.speed, &lo, &hi, "%.4g", s.flags);
  changed |= edited;
  fieldTooltip(scope.tip.c_str());
  offerWedge(k, defaultWedgeAxis("", f, r, false));
}

void FieldEditor::operator()(const char* k, int64_t& f, Range r, const char* doc) {
  const FieldScope scope = beginField(k, doc);
  const std::string label = fieldLabel(k);
  int64_t lo = static_cast<int64_t>(std::max(r.lo, -9e18)), hi = static_cast<int64_t>(std::min(r.hi, 9e18));
  ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp;
  if (lo >= 0 && hi > 1000) flags |= ImGuiSliderFlags_Logarithmic;
  changed |= ImGui::SliderScalar(label.c_str(), ImGuiDataType_S64, &f, &lo, &hi, "%lld", flags);
  fieldTooltip(scope.tip.c_str());
  offerWedge(k, defaultWedgeAxis("", static_cast<double>(f), r, true));
}

void FieldEditor::operator()(const char* k, Vec3& f, Range r, const char* doc) {
  const FieldScope scope = beginField(k, doc);
  const std::string label = fieldLabel(k);
  double lo = r.lo, hi = r.hi;
  const bool colour = std::string(k).find("albedo") != std::string::npos || std::string(k) == "tint" ||
                      std::string(k) == "color";
  if (colour && r.hi <= 1.0) {
    float c[3] = {float(f.x), float(f.y), float(f.z)};
    if (ImGui::ColorEdit3(label.c_str(), c, ImGuiColorEditFlags_Float)) {
      f = Vec3(std::clamp<double>(c[0], lo, hi), std::clamp<double>(c[1], lo, hi), std::clamp<double>(c[2], lo, hi));
      changed = true;
    }
  } else {
    const float speed = static_cast<float>(std::max(glm::length(f) * 0.005, 1e-3));
    changed |= ImGui::DragScalarN(label.c_str(), ImGuiDataType_Double, &f.x, 3, speed, &lo, &hi, "%.4g",
                                  ImGuiSliderFlags_AlwaysClamp);
  }
  fieldTooltip(scope.tip.c_str());
}

void FieldEditor::operator()(const char* k, Vec2& f, Range r, const char* doc) {
  const FieldScope scope = beginField(k, doc);
  const std::string label = fieldLabel(k);
  double lo = r.lo, hi = r.hi;
  const float speed = static_cast<float>(std::max(glm::length(f) * 0.005, 1e-3));
  changed |= ImGui::DragScalarN(label.c_str(), ImGuiDataType_Double, &f.x, 2, speed, &lo, &hi, "%.4g",
                                ImGuiSliderFlags_AlwaysClamp);
  fieldTooltip(scope.tip.c_str());
}

void FieldEditor::operator()(const char* k, bool& f, const char* doc) {
  const FieldScope scope = beginField(k, doc);
  changed |= ImGui::Checkbox(fieldLabel(k).c_str(), &f);
  fieldTooltip(scope.tip.c_str());
  WedgeAxisField axis;
  axis.list = "false,true";
  offerWedge(k, axis);
}

void FieldEditor::operator()(const char* k, std::string& f, const char* doc) {
  const FieldScope scope = beginField(k, doc);
  changed |= ImGui::InputText(fieldLabel(k).c_str(), &f, ImGuiInputTextFlags_EnterReturnsTrue);
  fieldTooltip(scope.tip.c_str());
}

void FieldEditor::operator()(const char* k, uint64_t& f, const char* doc) {
  const FieldScope scope = beginField(k, doc);
  changed |= ImGui::DragScalar(fieldLabel(k).c_str(), ImGuiDataType_U64, &f, 1.0f);
  fieldTooltip(scope.tip.c_str());
}

}  // namespace glow::ui
