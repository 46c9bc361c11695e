#include "editor/snapshots.h"

#include "io/preset_edit.h"
#include "pipeline/wedge.h"
#include "render/image_compare.h"

namespace glow::ui {

namespace {

// "alpha0=40": the last key of the pointer and the value as a label shows it.
std::string shortEdit(const PresetEdit& e) {
  const std::string key = e.pointer.substr(e.pointer.rfind('/') + 1);
  const std::string value = e.value.is_primitive() ? formatWedgeValue(e.value) : e.value.dump();
  return key + "=" + (value.size() > 24 ? value.substr(0, 21) + "..." : value);
}

}  // namespace

const Snapshot& Snapshots::take(const DisplayImage& image, const Scene& scene, int samplesPerPixel) {
  Snapshot s;
  s.id = nextId_++;
  s.scene = scene;
  s.image = image;
  s.samplesPerPixel = samplesPerPixel;
  s.label = "#" + std::to_string(s.id);
  if (!list_.empty()) {
    const std::vector<PresetEdit> changes = presetDifferences(presetToJson(list_.back().scene), presetToJson(scene));
    for (size_t i = 0; i < changes.size() && i < 2; ++i) s.label += (i ? ", " : "  ") + shortEdit(changes[i]);
    if (changes.size() > 2) s.label += " +" + std::to_string(changes.size() - 2);
  }
  list_.push_back(std::move(s));
  return list_.back();
}

void Snapshots::remove(size_t index) {
  if (index >= list_.size()) return;
  list_.erase(list_.begin() + static_cast<std::ptrdiff_t>(index));
  for (int* side : {&compare.a, &compare.b})
    if (*side == static_cast<int>(index)) *side = -1;
    else if (*side > static_cast<int>(index)) --*side;
}

const DisplayImage& Snapshots::side(int index, const DisplayImage& live) const {
  return index >= 0 && index < static_cast<int>(list_.size()) ? list_[index].image : live;
}

std::string Snapshots::sideLabel(int index) const {
  return index >= 0 && index < static_cast<int>(list_.size()) ? list_[index].label : "live";
}

DisplayImage Snapshots::compareImage(const DisplayImage& live) const {
  DisplayImage a = side(compare.a, live), b = side(compare.b, live);
  // A snapshot of a preview pass is a smaller image of the same frame: compared at the larger size.
  if ((a.width != b.width || a.height != b.height) && sameFrame(a, b)) {
    if (a.width >= b.width) b = nearestResized(b, a.width, a.height);
    else a = nearestResized(a, b.width, b.height);
  }
  if (compare.mode == SnapshotCompare::Mode::Difference) return differenceImage(a, b, compare.gain);
  return splitImage(a, b, compare.divider);
}

}  // namespace glow::ui
